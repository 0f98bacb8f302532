#pragma once
// Quad: IEEE binary128 (113-bit mantissa, GCC's __float128 and libquadmath) as a class, so that the
// templated flux code (gas.hpp, muscl.hpp, osher.hpp, boundary.hpp) runs on it unchanged: its
// unqualified sqrt / pow calls find the overloads below by argument-dependent lookup, as they find
// Dual's. Used only for the residual of the steady solver's last Newton steps (Euler::residual,
// extended = true): software arithmetic, about 115 times the cost of double (bench_kernels: 138 vs
// 1.2 ms per medium-grid residual on one rank).
#if defined(__SIZEOF_FLOAT128__) && defined(__x86_64__)
#include <quadmath.h>
#define HOPF_QUAD_T __float128
#define HOPF_QUAD_SQRT sqrtq
#define HOPF_QUAD_POW powq
#define HOPF_QUAD_ABS fabsq
#else  // e.g. aarch64, where long double is binary128 already (on other targets it is what there is)
#include <cmath>
#define HOPF_QUAD_T long double
#define HOPF_QUAD_SQRT sqrtl
#define HOPF_QUAD_POW powl
#define HOPF_QUAD_ABS fabsl
#endif

namespace hopf {

class Quad {
 public:
  Quad() = default;
  Quad(double d) : v_(d) {}  // NOLINT: implicit, as a double would convert
  double to_double() const { return double(v_); }

  Quad& operator+=(Quad b) { return v_ += b.v_, *this; }
  Quad& operator-=(Quad b) { return v_ -= b.v_, *this; }
  Quad& operator*=(Quad b) { return v_ *= b.v_, *this; }
  Quad& operator/=(Quad b) { return v_ /= b.v_, *this; }
  friend Quad operator+(Quad a, Quad b) { return a += b; }
  friend Quad operator-(Quad a, Quad b) { return a -= b; }
  friend Quad operator*(Quad a, Quad b) { return a *= b; }
  friend Quad operator/(Quad a, Quad b) { return a /= b; }
  friend Quad operator-(Quad a) { return raw(-a.v_); }
  friend bool operator<(Quad a, Quad b) { return a.v_ < b.v_; }
  friend bool operator>(Quad a, Quad b) { return a.v_ > b.v_; }
  friend bool operator<=(Quad a, Quad b) { return a.v_ <= b.v_; }
  friend bool operator>=(Quad a, Quad b) { return a.v_ >= b.v_; }
  friend Quad sqrt(Quad a) { return raw(HOPF_QUAD_SQRT(a.v_)); }
  friend Quad pow(Quad a, Quad b) { return raw(HOPF_QUAD_POW(a.v_, b.v_)); }
  friend Quad abs(Quad a) { return raw(HOPF_QUAD_ABS(a.v_)); }

 private:
  static Quad raw(HOPF_QUAD_T x) {
    Quad q;
    q.v_ = x;
    return q;
  }
  HOPF_QUAD_T v_ = 0;
};

}  // namespace hopf

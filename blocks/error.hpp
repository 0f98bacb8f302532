#pragma once
// The errors of the whole code, in four classes a script can tell apart (the command line's exit codes,
// the Python module's exceptions; docs/numerics.md "Errors and exit codes"):
//   InputError   the user's input cannot be used: a case file, an option, a geometry or grid file, a
//                checkpoint, a restart with other settings. Found before any output is touched. Exit 2.
//   SolveError   a solve failed: no convergence, a breakdown, a singular pivot, a runaway. Exit 1.
//   Interrupted  SIGINT or SIGTERM arrived; the run stopped at a safe place. Exit 130 or 143.
//   InternalError  anything else: a broken invariant of the code, a file that cannot be written (a full
//                disk), an exception from outside the code. Exit 3.
// Each message says what, where and what to do. Error is the common base; it is never thrown bare.
#include <sstream>
#include <stdexcept>
#include <string>

namespace hopf {

enum class ErrorKind { input = 0, solve = 1, interrupted = 2, internal = 3 };

// "input", "solve", "interrupted", "internal": the names summary.json and the tests use.
inline const char* name(ErrorKind k) {
  switch (k) {
    case ErrorKind::input: return "input";
    case ErrorKind::solve: return "solve";
    case ErrorKind::interrupted: return "interrupted";
    case ErrorKind::internal: return "internal";
  }
  return "internal";
}

class Error : public std::runtime_error {
 public:
  ErrorKind kind() const { return kind_; }

 protected:
  Error(ErrorKind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}

 private:
  ErrorKind kind_;
};

class InputError : public Error {
 public:
  explicit InputError(const std::string& what) : Error(ErrorKind::input, what) {}
};

class SolveError : public Error {
 public:
  explicit SolveError(const std::string& what) : Error(ErrorKind::solve, what) {}
};

class Interrupted : public Error {
 public:
  explicit Interrupted(const std::string& what) : Error(ErrorKind::interrupted, what) {}
};

class InternalError : public Error {
 public:
  explicit InternalError(const std::string& what) : Error(ErrorKind::internal, what) {}
};

// Throws the class kind names, with message what (a wrap keeps its class this way).
[[noreturn]] inline void throw_as(ErrorKind kind, const std::string& what) {
  switch (kind) {
    case ErrorKind::input: throw InputError(what);
    case ErrorKind::solve: throw SolveError(what);
    case ErrorKind::interrupted: throw Interrupted(what);
    case ErrorKind::internal: break;
  }
  throw InternalError(what);
}

// "section.key = value: what is allowed", for impossible parameter values.
template <class T>
[[noreturn]] void param_error(const char* section, const char* key, const T& value, const char* allowed) {
  std::ostringstream m;
  m << section << "." << key << " = " << value << ": " << allowed;
  throw InputError(m.str());
}

}  // namespace hopf

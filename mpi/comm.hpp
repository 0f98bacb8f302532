#pragma once
// The communicator the rest of the code sees: rank, size, reductions, and a prompt whole-job abort.
#include <mpi.h>

#include <exception>

#include <string>
#include <vector>

#include "blocks/error.hpp"

namespace hopf {

// MPI_Init / MPI_Finalize for main(); MPI errors abort the job with the message.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

// Time and traffic of this rank's MPI calls since the start (reductions, halo exchanges): for the
// benchmarks' communication figures. Wall time inside the calls, waiting for other ranks included.
struct MpiStats {
  double seconds = 0;               // in MPI calls
  long long reductions = 0;         // collective calls (allreduce, broadcast, gather)
  long long halo_exchanges = 0;     // HaloExchange::begin calls
  long long halo_messages = 0;      // point-to-point messages sent
  long long halo_bytes = 0;         // bytes sent in them
};
MpiStats& mpi_stats();

// Adds the time from construction to destruction to mpi_stats().seconds.
class MpiTimer {
 public:
  MpiTimer() : t0_(MPI_Wtime()) {}
  ~MpiTimer() { mpi_stats().seconds += MPI_Wtime() - t0_; }
  MpiTimer(const MpiTimer&) = delete;
  MpiTimer& operator=(const MpiTimer&) = delete;

 private:
  double t0_;
};

class Comm {
 public:
  explicit Comm(MPI_Comm c = MPI_COMM_WORLD);
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  MPI_Comm raw() const { return comm_; }

  double sum(double v) const;
  double max(double v) const;
  long long sum(long long v) const;
  void sum(std::vector<double>& v) const;  // element-wise, in place
  void barrier() const;
  void broadcast(std::vector<double>& v, int root = 0) const;
  // Every rank's values concatenated in rank order, on rank 0 (empty elsewhere).
  std::vector<double> gather_root(const std::vector<double>& local) const;
  // The same on every rank.
  std::vector<double> gather_all(const std::vector<double>& local) const;
  // True on every rank when any rank passes true (to agree on a failure before acting on it).
  bool any(bool flag) const;
  // For work one rank did alone (rank 0 writing a file, rank 0's dense eigensolve): `failure` is what that
  // rank caught (null elsewhere). When any rank holds one, every rank throws it with its class (an
  // InternalError for an exception that is not a hopf::Error), the message on the ranks that have one and
  // `elsewhere` on the others. Collective.
  void rethrow_if_any(const std::exception_ptr& failure, const std::string& elsewhere) const;

  // A barrier that gives up: true when every rank has reached it within `seconds`. For the error path
  // (is this failure shared by all ranks, or is some rank still busy elsewhere?).
  bool all_arrive_within(double seconds) const;

  // Ends the whole job from any one rank, with "rank R: message" on stderr.
  [[noreturn]] void abort(const std::string& message, int code = 1) const;

 private:
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
};

}  // namespace hopf

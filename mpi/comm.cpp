#include "mpi/comm.hpp"

#include <unistd.h>

#include <cstdio>

namespace hopf {

MpiStats& mpi_stats() {
  static MpiStats s;
  return s;
}

namespace {

// One collective call, timed and counted.
template <class Call>
void collective(Call call) {
  MpiTimer t;
  ++mpi_stats().reductions;
  call();
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  int ok = 0;
  MPI_Initialized(&ok);
  if (!ok) MPI_Init(&argc, &argv);
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
}

MpiSession::~MpiSession() {
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
}

Comm::Comm(MPI_Comm c) : comm_(c) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

double Comm::sum(double v) const {
  double r = 0;
  collective([&] { MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_SUM, comm_); });
  return r;
}

double Comm::max(double v) const {
  double r = 0;
  collective([&] { MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MAX, comm_); });
  return r;
}

long long Comm::sum(long long v) const {
  long long r = 0;
  collective([&] { MPI_Allreduce(&v, &r, 1, MPI_LONG_LONG, MPI_SUM, comm_); });
  return r;
}

void Comm::sum(std::vector<double>& v) const {
  collective([&] { MPI_Allreduce(MPI_IN_PLACE, v.data(), int(v.size()), MPI_DOUBLE, MPI_SUM, comm_); });
}

void Comm::barrier() const {
  collective([&] { MPI_Barrier(comm_); });
}

void Comm::broadcast(std::vector<double>& v, int root) const {
  collective([&] { MPI_Bcast(v.data(), int(v.size()), MPI_DOUBLE, root, comm_); });
}

std::vector<double> Comm::gather_root(const std::vector<double>& local) const {
  int n = int(local.size());
  std::vector<int> counts(size_), displs(size_, 0);
  collective([&] { MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_); });
  std::vector<double> all;
  if (root()) {
    for (int r = 1; r < size_; ++r) displs[r] = displs[r - 1] + counts[r - 1];
    all.resize(size_t(displs.back()) + counts.back());
  }
  collective([&] { MPI_Gatherv(local.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, comm_); });
  return all;
}

std::vector<double> Comm::gather_all(const std::vector<double>& local) const {
  int n = int(local.size());
  std::vector<int> counts(size_), displs(size_, 0);
  collective([&] { MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_); });
  for (int r = 1; r < size_; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  std::vector<double> all(size_t(displs.back()) + counts.back());
  collective([&] { MPI_Allgatherv(local.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, comm_); });
  return all;
}

bool Comm::all_arrive_within(double seconds) const {
  MPI_Request req;
  MPI_Ibarrier(comm_, &req);
  const double t0 = MPI_Wtime();
  int done = 0;
  while (true) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done) return true;
    if (MPI_Wtime() - t0 > seconds) return false;  // the request is left pending: the job is about to end
    usleep(1000);
  }
}

bool Comm::any(bool flag) const {
  int in = flag ? 1 : 0, out = 0;
  collective([&] { MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MAX, comm_); });
  return out != 0;
}

void Comm::rethrow_if_any(const std::exception_ptr& failure, const std::string& elsewhere) const {
  int kind = -1;
  std::string what;
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const Error& e) {
      kind = int(e.kind()), what = e.what();
    } catch (const std::exception& e) {
      kind = int(ErrorKind::internal), what = std::string("internal error: ") + e.what();
    } catch (...) {
      kind = int(ErrorKind::internal), what = "internal error: an exception that is no std::exception";
    }
  }
  int worst = -1;
  collective([&] { MPI_Allreduce(&kind, &worst, 1, MPI_INT, MPI_MAX, comm_); });
  if (worst >= 0) throw_as(ErrorKind(worst), what.empty() ? elsewhere : what);
}

void Comm::abort(const std::string& message, int code) const {
  if (size_ > 1) std::fprintf(stderr, "hopf: rank %d: %s\n", rank_, message.c_str());
  else std::fprintf(stderr, "hopf: %s\n", message.c_str());
  std::fflush(stderr);
  MPI_Abort(comm_, code);
  std::_Exit(code);  // not reached
}

}  // namespace hopf

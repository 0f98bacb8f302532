#include "mpi/index_halo.hpp"

#include <map>

namespace hopf {

IndexHalo::IndexHalo(const Comm& comm, const std::vector<std::pair<int, int>>& ghosts)
    : comm_(comm), n_ghosts_(int(ghosts.size())) {
  const int P = comm.size();
  std::map<int, Peer> by_rank;
  std::vector<std::vector<int>> want(P);  // indices asked of each owner
  for (int g = 0; g < n_ghosts_; ++g) {
    const auto [r, idx] = ghosts[g];
    by_rank[r].rank = r;
    by_rank[r].recv.push_back(g);
    want[r].push_back(idx);
  }
  std::vector<int> nsend(P), nrecv(P);
  for (int r = 0; r < P; ++r) nsend[r] = int(want[r].size());
  {
    MpiTimer t;
    MPI_Alltoall(nsend.data(), 1, MPI_INT, nrecv.data(), 1, MPI_INT, comm.raw());
  }
  std::vector<int> sdisp(P + 1, 0), rdisp(P + 1, 0), sflat, rflat;
  for (int r = 0; r < P; ++r) {
    sdisp[r + 1] = sdisp[r] + nsend[r], rdisp[r + 1] = rdisp[r] + nrecv[r];
    sflat.insert(sflat.end(), want[r].begin(), want[r].end());
  }
  rflat.resize(rdisp[P]);
  {
    MpiTimer t;
    MPI_Alltoallv(sflat.data(), nsend.data(), sdisp.data(), MPI_INT, rflat.data(), nrecv.data(), rdisp.data(), MPI_INT,
                  comm.raw());
  }
  mpi_stats().reductions += 2;
  for (int r = 0; r < P; ++r) {
    if (nrecv[r] == 0 && nsend[r] == 0) continue;
    Peer& p = by_rank[r];
    p.rank = r;
    p.send.assign(rflat.begin() + rdisp[r], rflat.begin() + rdisp[r + 1]);
  }
  for (auto& [r, p] : by_rank) peers_.push_back(std::move(p));
}

void IndexHalo::exchange(const double* x, double* ghost, int width) const {
  if (peers_.empty()) return;
  std::vector<std::vector<double>> sendbuf(peers_.size()), recvbuf(peers_.size());
  std::vector<MPI_Request> req;
  req.reserve(2 * peers_.size());
  MpiTimer t;
  MpiStats& st = mpi_stats();
  for (size_t k = 0; k < peers_.size(); ++k) {
    const Peer& p = peers_[k];
    if (p.recv.empty()) continue;
    recvbuf[k].resize(p.recv.size() * width);
    req.emplace_back();
    MPI_Irecv(recvbuf[k].data(), int(recvbuf[k].size()), MPI_DOUBLE, p.rank, 7, comm_.raw(), &req.back());
  }
  for (size_t k = 0; k < peers_.size(); ++k) {
    const Peer& p = peers_[k];
    if (p.send.empty()) continue;
    sendbuf[k].resize(p.send.size() * width);
    for (size_t m = 0; m < p.send.size(); ++m)
      for (int v = 0; v < width; ++v) sendbuf[k][m * width + v] = x[size_t(p.send[m]) * width + v];
    req.emplace_back();
    MPI_Isend(sendbuf[k].data(), int(sendbuf[k].size()), MPI_DOUBLE, p.rank, 7, comm_.raw(), &req.back());
    ++st.halo_messages, st.halo_bytes += (long long)sendbuf[k].size() * 8;
  }
  ++st.halo_exchanges;
  MPI_Waitall(int(req.size()), req.data(), MPI_STATUSES_IGNORE);
  for (size_t k = 0; k < peers_.size(); ++k) {
    const Peer& p = peers_[k];
    for (size_t m = 0; m < p.recv.size(); ++m)
      for (int v = 0; v < width; ++v) ghost[size_t(p.recv[m]) * width + v] = recvbuf[k][m * width + v];
  }
}

}  // namespace hopf

#include "mpi/halo.hpp"

#include <algorithm>
#include <map>

namespace hopf {
namespace {
constexpr int kHaloTag = 4201;
}

HaloPlan::HaloPlan(const Layout& layout, int rank) {
  const auto& subs = layout.subs();
  std::vector<int> local_index(subs.size(), -1);
  for (int s = 0, k = 0; s < int(subs.size()); ++s)
    if (subs[s].rank == rank) local_index[s] = k++;
  std::map<int, Peer> peers;
  // Every rank walks every ghost of every sub-block in the same global order, so the send list on
  // one rank and the receive list on its peer come out in the same order with no messages.
  for (int s = 0; s < int(subs.size()); ++s) {
    const SubShape shape_dst{subs[s].nci(), subs[s].ncj()};
    layout.for_each_ghost(s, [&](int li, int lj) {
      const Layout::Source src = layout.ghost_source(s, li, lj);
      if (!src.is_cell) return;
      const int from_rank = subs[src.sub].rank, to_rank = subs[s].rank;
      if (from_rank != rank && to_rank != rank) return;
      const SubShape shape_src{subs[src.sub].nci(), subs[src.sub].ncj()};
      const Slot from{local_index[src.sub], shape_src.slot(src.li, src.lj)};
      const Slot to{local_index[s], shape_dst.slot(li, lj)};
      if (from_rank == rank && to_rank == rank) local_.push_back({from, to});
      else if (to_rank == rank) peers[from_rank].recv.push_back(to);
      else peers[to_rank].send.push_back(from);
    });
  }
  for (auto& [r, p] : peers) {
    p.rank = r;
    peers_.push_back(std::move(p));
  }
}

long long HaloPlan::bytes_sent(int nvar) const {
  long long n = 0;
  for (const Peer& p : peers_) n += (long long)p.send.size() * nvar * sizeof(double);
  return n;
}

long long HaloPlan::ghost_cells() const {
  long long n = (long long)local_.size();
  for (const Peer& p : peers_) n += (long long)p.recv.size();
  return n;
}

HaloExchange::HaloExchange(const HaloPlan& plan, Field& field) : plan_(plan), field_(field) {
  sendbuf_.resize(plan.peers().size());
  recvbuf_.resize(plan.peers().size());
}

HaloExchange::~HaloExchange() {
  if (in_flight_) finish();
}

void HaloExchange::begin() {
  const int nv = field_.nvar();
  const MPI_Comm comm = field_.comm().raw();
  const auto& peers = plan_.peers();
  requests_.assign(2 * peers.size(), MPI_REQUEST_NULL);
  MpiStats& st = mpi_stats();
  ++st.halo_exchanges;
  for (size_t p = 0; p < peers.size(); ++p) {
    recvbuf_[p].resize(peers[p].recv.size() * nv);
    MpiTimer t;
    MPI_Irecv(recvbuf_[p].data(), int(recvbuf_[p].size()), MPI_DOUBLE, peers[p].rank, kHaloTag, comm,
              &requests_[p]);
  }
  for (size_t p = 0; p < peers.size(); ++p) {
    std::vector<double>& buf = sendbuf_[p];
    buf.resize(peers[p].send.size() * nv);
    double* out = buf.data();
    for (const HaloPlan::Slot& s : peers[p].send) out = std::copy_n(field_.sub(s.sub).data() + s.cell * nv, nv, out);
    ++st.halo_messages;
    st.halo_bytes += (long long)(buf.size() * sizeof(double));
    MpiTimer t;
    MPI_Isend(buf.data(), int(buf.size()), MPI_DOUBLE, peers[p].rank, kHaloTag, comm,
              &requests_[peers.size() + p]);
  }
  for (const HaloPlan::Copy& c : plan_.local())
    std::copy_n(field_.sub(c.from.sub).data() + c.from.cell * nv, nv, field_.sub(c.to.sub).data() + c.to.cell * nv);
  in_flight_ = true;
}

void HaloExchange::finish() {
  if (!in_flight_) return;
  const int nv = field_.nvar();
  {
    MpiTimer t;
    MPI_Waitall(int(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  }
  const auto& peers = plan_.peers();
  for (size_t p = 0; p < peers.size(); ++p) {
    const double* in = recvbuf_[p].data();
    for (const HaloPlan::Slot& s : peers[p].recv) {
      std::copy_n(in, nv, field_.sub(s.sub).data() + s.cell * nv);
      in += nv;
    }
  }
  in_flight_ = false;
}

void exchange_halo(const HaloPlan& plan, Field& field) {
  HaloExchange ex(plan, field);
  ex.begin();
  ex.finish();
}

}  // namespace hopf

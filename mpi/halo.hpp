#pragma once
// Halo exchange as cached data (the AMReX way): a plan built once from the layout, listing per peer
// rank which interior cells to send and which ghost cells to fill, plus the on-rank copies; then a
// two-phase exchange so interior work can overlap the messages.
#include <vector>

#include "mpi/field.hpp"

namespace hopf {

class HaloPlan {
 public:
  HaloPlan(const Layout& layout, int rank);

  struct Slot {
    int sub;      // local sub-block index on this rank
    size_t cell;  // SubShape::slot(li, lj)
  };
  struct Copy {
    Slot from, to;
  };
  struct Peer {
    int rank;
    std::vector<Slot> send, recv;  // same order on both ends of each message
  };
  const std::vector<Copy>& local() const { return local_; }
  const std::vector<Peer>& peers() const { return peers_; }

  int messages() const { return int(peers_.size()); }       // sent per exchange (and received)
  long long bytes_sent(int nvar) const;                     // per exchange
  long long ghost_cells() const;                            // filled per exchange, local copies included

 private:
  std::vector<Copy> local_;
  std::vector<Peer> peers_;
};

// One exchange in flight: begin() posts receives, packs and sends, and does the local copies;
// finish() waits and unpacks. The destructor completes an unfinished exchange.
class HaloExchange {
 public:
  HaloExchange(const HaloPlan& plan, Field& field);
  ~HaloExchange();
  HaloExchange(const HaloExchange&) = delete;
  HaloExchange& operator=(const HaloExchange&) = delete;
  void begin();
  void finish();

 private:
  const HaloPlan& plan_;
  Field& field_;
  std::vector<std::vector<double>> sendbuf_, recvbuf_;
  std::vector<MPI_Request> requests_;
  bool in_flight_ = false;
};

// Blocking convenience: begin + finish.
void exchange_halo(const HaloPlan& plan, Field& field);

}  // namespace hopf

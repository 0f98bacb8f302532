#pragma once
// Halo exchange for unknowns numbered per rank (the multilevel preconditioner's coarse levels): a
// vector holds this rank's n values per unknown, then one slot per ghost, each ghost naming its owner
// (rank, index among the owner's unknowns). The plan is built once, collectively: each rank tells each
// owner which of its unknowns it needs; an exchange then sends and receives one message per peer.
#include <utility>
#include <vector>

#include "mpi/comm.hpp"

namespace hopf {

class IndexHalo {
 public:
  // ghosts[g] = (owner rank, index there); never this rank. Collective.
  IndexHalo(const Comm& comm, const std::vector<std::pair<int, int>>& ghosts);

  // x[(n_local + g) * width ...] <- the owner's x[index * width ...], for width values per unknown. Collective.
  void exchange(double* x, int n_local, int width) const { exchange(x, x + size_t(n_local) * width, width); }
  // The same from the owned values in one array into the ghosts' in another: ghost[g * width ...]. Collective.
  void exchange(const double* owned, double* ghost, int width) const;
  int ghosts() const { return n_ghosts_; }
  int messages() const { return int(peers_.size()); }

 private:
  struct Peer {
    int rank;
    std::vector<int> send;  // my unknowns this peer needs, in its order
    std::vector<int> recv;  // my ghost slots it fills, in that order
  };
  Comm comm_;
  std::vector<Peer> peers_;
  int n_ghosts_ = 0;
};

}  // namespace hopf

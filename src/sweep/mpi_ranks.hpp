#pragma once
// The MPI side of a sweep, present when drumroll is built with MPI (OpenMPI from Debian) and
// launched by mpirun; otherwise a single rank. Only strings travel: each rank's result rows as
// JSON text, gathered on rank 0.
#include <string>
#include <vector>

namespace drumroll::sweep {

class Ranks {
 public:
  Ranks(int* argc, char*** argv);  // initialises MPI only under mpirun/srun
  ~Ranks();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  int local_size() const { return local_size_; }  // ranks on this node
  // Rank 0 receives every rank's text in rank order; the others get an empty list.
  std::vector<std::string> gather(const std::string& mine) const;

 private:
  int rank_ = 0, size_ = 1, local_size_ = 1;
  bool mpi_ = false;
};

}  // namespace drumroll::sweep

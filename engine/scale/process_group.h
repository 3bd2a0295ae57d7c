#pragma once
// The processes one run is spread over: the MPI world when the program was started by mpirun, srun or
// another MPI launcher (Open MPI), else this process alone. MPI is initialized on first use and
// finalized at exit; a run without a launcher never touches MPI. Every collective here must be called
// by every process of the group, in the same order.

#include <string>

namespace slip::scale {

class ProcessGroup {
 public:
  /// The group of this process (initializes MPI on the first call when launched by MPI).
  static ProcessGroup& World();

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Started by an MPI launcher (possibly with one process).
  bool distributed() const { return mpi_; }

  void Barrier();
  /// The first error message of the lowest rank that has one ("" = none had one), on every rank.
  std::string FirstError(const std::string& own_error);
  /// Rank 0's `value` on every rank.
  std::string Broadcast(const std::string& value);

 private:
  ProcessGroup();
  int rank_ = 0, size_ = 1;
  bool mpi_ = false;
};

/// Whether an MPI launcher started this process (its environment says so: Open MPI, PMIx or Slurm's PMI).
bool LaunchedByMpi();

}  // namespace slip::scale

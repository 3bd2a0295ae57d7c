#include "engine/scale/process_group.h"

#include <mpi.h>

#include <cstdlib>
#include <vector>

namespace slip::scale {
namespace {

void FinalizeAtExit() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

}  // namespace

bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

ProcessGroup::ProcessGroup() {
  if (!LaunchedByMpi()) return;
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) {
    MPI_Init(nullptr, nullptr);
    std::atexit(FinalizeAtExit);
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  mpi_ = true;
}

ProcessGroup& ProcessGroup::World() {
  static ProcessGroup group;
  return group;
}

void ProcessGroup::Barrier() {
  if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
}

std::string ProcessGroup::FirstError(const std::string& own_error) {
  if (!mpi_) return own_error;
  // the lowest rank with an error, then its message from there
  int mine = own_error.empty() ? size_ : rank_, first = size_;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size_) return "";
  int length = static_cast<int>(own_error.size());
  MPI_Bcast(&length, 1, MPI_INT, first, MPI_COMM_WORLD);
  std::string message = rank_ == first ? own_error : std::string(static_cast<size_t>(length), '\0');
  MPI_Bcast(message.data(), length, MPI_CHAR, first, MPI_COMM_WORLD);
  return message;
}

std::string ProcessGroup::Broadcast(const std::string& value) {
  if (!mpi_) return value;
  int length = static_cast<int>(value.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string out = rank_ == 0 ? value : std::string(static_cast<size_t>(length), '\0');
  MPI_Bcast(out.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
  return out;
}

}  // namespace slip::scale

# slip_scale: runs spread over processes (Open MPI when launched by mpirun/srun) and threads, cut into
# blocks that are written whole, listed in a manifest, resumed and merged in index order.
add_library(slip_scale
  block_directory.cpp
  block_plan.cpp
  block_stage.cpp
  file_digest.cpp
  process_group.cpp
  sharded_run.cpp
)
target_link_libraries(slip_scale PUBLIC slip_core nlohmann_json::nlohmann_json slip_options
  PRIVATE MPI::MPI_CXX fmt::fmt Threads::Threads)
# the C API only, not the deprecated C++ bindings
target_compile_definitions(slip_scale PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)

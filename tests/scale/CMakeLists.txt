# engine/scale: block plans and selections, the block folder, the stage runner, file digests (one process here;
# several processes are tested end to end with mpirun in tests/tools/slipsim/sharded_run_test.sh).
slip_add_test(slip_scale_tests unit
  SOURCES block_plan_test.cpp block_directory_test.cpp block_stage_test.cpp file_digest_test.cpp
  LIBS slip_scale slip_core nlohmann_json::nlohmann_json)

# The CLI's own helpers (progress output, the object template) as unit tests.
set(SLIPSIM_SRC ${CMAKE_SOURCE_DIR}/tools/slipsim)
slip_add_test(slip_cli_tests unit
  SOURCES progress_line_test.cpp object_template_command_test.cpp
    ${SLIPSIM_SRC}/progress_line.cpp ${SLIPSIM_SRC}/object_template_command.cpp ${SLIPSIM_SRC}/object_options.cpp
  LIBS slip_sim slip_core CLI11::CLI11 fmt::fmt)

# The CLI end to end: exit codes, one-line errors, JSON, --help on every subcommand.
set(SLIPSIM $<TARGET_FILE:slipsim>)
set(CLI_TEST ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh)
add_test(NAME slipsim_cli COMMAND bash ${CLI_TEST} ${SLIPSIM} ${CMAKE_SOURCE_DIR})
set_tests_properties(slipsim_cli PROPERTIES LABELS scene)

# "Bring your own object" (README): a plain URDF through every command
add_test(NAME slipsim_own_object COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/own_object_test.sh ${SLIPSIM} ${CMAKE_SOURCE_DIR})
set_tests_properties(slipsim_own_object PROPERTIES LABELS scene)

# The simulated cell behind `slipsim serve` (requests in, state packages out), without sockets.
slip_add_test(slip_sim_cell_tests sim
  SOURCES sim_cell_test.cpp ${SLIPSIM_SRC}/sim_cell.cpp
  LIBS slip_scenario slip_sim slip_core nlohmann_json::nlohmann_json)

# The hardware bridge end to end on loopback: `slipsim bridge --allow-motion` against `slipsim serve
# --lock-step` (timed_stopper and dpm_stopper on Training A and B, compared with `slipsim run`), the
# faults, a dry run.
add_executable(slip_write_test_dpm_model write_test_dpm_model.cpp)
target_link_libraries(slip_write_test_dpm_model PRIVATE slip_dpm slip_controllers slip_options)
foreach(controller timed_stopper dpm_stopper)
  add_test(NAME slipsim_bridge_e2e_${controller}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bridge_e2e_test.sh ${SLIPSIM} ${CMAKE_SOURCE_DIR}
      $<TARGET_FILE:slip_write_test_dpm_model> ${controller})
  set_tests_properties(slipsim_bridge_e2e_${controller} PROPERTIES LABELS scene TIMEOUT 300)
  # Training B: the marginal slip, where a different arm path shows first
  add_test(NAME slipsim_bridge_e2e_${controller}_train_b
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bridge_e2e_test.sh ${SLIPSIM} ${CMAKE_SOURCE_DIR}
      $<TARGET_FILE:slip_write_test_dpm_model> ${controller} modbus train_b)
  set_tests_properties(slipsim_bridge_e2e_${controller}_train_b PROPERTIES LABELS scene TIMEOUT 300)
endforeach()
add_test(NAME slipsim_bridge_e2e_timed_stopper_urcap
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bridge_e2e_test.sh ${SLIPSIM} ${CMAKE_SOURCE_DIR}
    $<TARGET_FILE:slip_write_test_dpm_model> timed_stopper urcap)
set_tests_properties(slipsim_bridge_e2e_timed_stopper_urcap PROPERTIES LABELS scene TIMEOUT 300)
foreach(fault drop_rtde delay malformed gripper_gone tactile_stall protective_stop dry_run bad_input)
  add_test(NAME slipsim_bridge_fault_${fault}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bridge_fault_test.sh ${SLIPSIM} ${CMAKE_SOURCE_DIR} ${fault})
  set_tests_properties(slipsim_bridge_fault_${fault} PROPERTIES LABELS scene TIMEOUT 300)
endforeach()
add_test(NAME slipsim_bridge_collect COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bridge_collect_test.sh ${SLIPSIM} ${CMAKE_SOURCE_DIR})
set_tests_properties(slipsim_bridge_collect PROPERTIES LABELS scene TIMEOUT 300)

# Scale-out: collect and evaluate under mpirun -np 1/2/4, as a job array and resumed after a kill give
# the plain run's bytes; bad blocks are one line, exit 2, nothing merged.
add_test(NAME slipsim_sharded_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sharded_run_test.sh ${SLIPSIM} ${CMAKE_SOURCE_DIR})
set_tests_properties(slipsim_sharded_run PROPERTIES LABELS scene TIMEOUT 900)

# `slipsim randomize-objects` end to end: a pool, its bytes, JSON, a bad spec's exit code
add_test(NAME slipsim_randomize_objects
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/randomize_objects_test.sh ${SLIPSIM} ${CMAKE_SOURCE_DIR})
set_tests_properties(slipsim_randomize_objects PROPERTIES LABELS scene)

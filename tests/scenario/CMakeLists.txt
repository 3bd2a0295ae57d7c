slip_add_test(slip_scenario_tests scene
  SOURCES calibration_test.cpp experiment_test.cpp experiment_scene_test.cpp scene_loader_test.cpp scene_smoke_test.cpp slip_procedure_test.cpp calibrated_slip_convergence_test.cpp
    slip_trajectory_hash_test.cpp stop_evaluation_test.cpp episode_test.cpp
  LIBS slip_scenario slip_controllers slip_test_support)
# the cross-build determinism check: pinned trajectory hashes of one plain and one slip scene
slip_add_test(slip_golden_trajectory_tests scene
  SOURCES golden_trajectory_test.cpp
  LIBS slip_scenario)

slip_add_test(slip_scenario_tests scene
  SOURCES experiment_test.cpp experiment_scene_test.cpp scene_loader_test.cpp scene_smoke_test.cpp slip_procedure_test.cpp
          stop_evaluation_test.cpp episode_test.cpp
  LIBS slip_scenario slip_controllers slip_test_support)

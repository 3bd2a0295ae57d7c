# slip_scenario: scene files (YAML) and headless scene runs.
add_library(slip_scenario
  calibration.cpp
  experiment.cpp
  experiment_scene.cpp
  scene_loader.cpp
  scene_run.cpp
  slip_procedure.cpp
  slip_trajectory_hash.cpp
)
target_link_libraries(slip_scenario PUBLIC slip_sim slip_core PRIVATE slip_config yaml-cpp)

# slip_episode: one episode (robot, controller, timed events) through the control loop; engine/core only.
add_library(slip_episode episode.cpp)
target_link_libraries(slip_episode PUBLIC slip_core slip_options)

# slip_scenario: scene files (YAML), headless scene runs, experiments on the simulated robot, the
# free slip and the grid search.
add_library(slip_scenario
  calibration.cpp
  experiment.cpp
  experiment_scene.cpp
  scene_loader.cpp
  scene_run.cpp
  slip_procedure.cpp
  slip_trajectory_hash.cpp
  stop_evaluation.cpp
)
target_link_libraries(slip_scenario PUBLIC slip_episode slip_grasp_procedure slip_sim slip_core nlohmann_json::nlohmann_json
  PRIVATE slip_config yaml-cpp)

# slipsim: every command; it links no LibTorch, so a command starts in a fraction of a second.
# `slipsim train` execs slipsim_train (built next to it, the one program with LibTorch) on the same
# command line; both declare the train options from train_command.cpp.
add_executable(slipsim main.cpp inspect_command.cpp objects_command.cpp run_command.cpp slip_command.cpp)
target_sources(slipsim PRIVATE collect_command.cpp train_command.cpp training_program.cpp analyze_command.cpp
  dataset_stats_command.cpp)
target_link_libraries(slipsim PRIVATE slip_dpm_learning)
add_executable(slipsim_train train_main.cpp train_command.cpp progress_line.cpp train_sweep.cpp sharded_options.cpp)
target_link_libraries(slipsim_train PRIVATE slip_dpm_training slip_dpm_learning slip_scale slip_config slip_core CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json slip_options)
add_dependencies(slipsim slipsim_train)
target_link_libraries(slipsim PRIVATE slip_scenario slip_sim slip_core CLI11::CLI11 spdlog::spdlog fmt::fmt
  nlohmann_json::nlohmann_json slip_options)
target_sources(slipsim PRIVATE evaluate_command.cpp experiment_output.cpp)
target_link_libraries(slipsim PRIVATE slip_controllers)
target_sources(slipsim PRIVATE render_command.cpp view_command.cpp)
target_link_libraries(slipsim PRIVATE slip_scene_player)
if(SLIP_RENDER_GL)
  target_link_libraries(slipsim PRIVATE slip_viewer)
  target_compile_definitions(slipsim PRIVATE SLIP_HAS_VIEWER)
endif()
target_sources(slipsim PRIVATE bench_command.cpp)
target_sources(slipsim PRIVATE object_options.cpp object_template_command.cpp progress_line.cpp sharded_options.cpp gridsearch_many.cpp)
# the hardware bridge: `serve` (the simulator behind the robot's protocols) and `bridge` (a controller
# on the real robot); engine/hardware links no simulator, the sim glue (SimCell) lives here
target_sources(slipsim PRIVATE serve_command.cpp sim_cell.cpp bridge_command.cpp bridge_recorder.cpp label_stream.cpp)
target_link_libraries(slipsim PRIVATE slip_hardware)
# domain randomization: generated object pools
target_sources(slipsim PRIVATE randomize_objects_command.cpp)
target_link_libraries(slipsim PRIVATE slip_dpm_randomization)

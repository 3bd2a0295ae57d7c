add_executable(slipsim main.cpp inspect_command.cpp objects_command.cpp run_command.cpp slip_command.cpp)
target_sources(slipsim PRIVATE collect_command.cpp train_command.cpp analyze_command.cpp)
target_link_libraries(slipsim PRIVATE slip_dpm)
target_link_libraries(slipsim PRIVATE slip_scenario slip_sim slip_core CLI11::CLI11 spdlog::spdlog fmt::fmt
  nlohmann_json::nlohmann_json slip_options)
target_sources(slipsim PRIVATE evaluate_command.cpp experiment_output.cpp)
target_link_libraries(slipsim PRIVATE slip_controllers)
target_sources(slipsim PRIVATE render_command.cpp)
target_link_libraries(slipsim PRIVATE slip_scene_player)

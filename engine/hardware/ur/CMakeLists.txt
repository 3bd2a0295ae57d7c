# slip_hw_ur: the UR controller's protocols (RTDE, the bridge's control program, dashboard), their
# client (UrArmLink) and server (UrSimServer). Links slip_core and slip_hw_net only.
add_library(slip_hw_ur
  rtde_protocol.cpp
  rtde_field_table.cpp
  rtde_client.cpp
  rtde_server.cpp
  ur_control_program.cpp
  ur_program_executor.cpp
  ur_script_sender.cpp
  ur_line_server.cpp
  ur_dashboard_protocol.cpp
  ur_dashboard_client.cpp
  ur_sim_server.cpp
  ur_arm_link.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(slip_hw_ur PUBLIC slip_core slip_hw_net PRIVATE Threads::Threads slip_options)

# slip_hw_robotiq: the Robotiq 2F-85 over Modbus RTU (libmodbus client, own RTU server on a
# pseudo-terminal) and over the URCap socket (TCP helpers of ../net); one register bank for the servers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMODBUS REQUIRED IMPORTED_TARGET libmodbus)
add_library(slip_hw_robotiq
  gripper_register_bank.cpp
  modbus_rtu_frame.cpp
  robotiq_modbus_link.cpp
  robotiq_modbus_server.cpp
  robotiq_register_codec.cpp
  robotiq_urcap_link.cpp
  robotiq_urcap_protocol.cpp
  robotiq_urcap_server.cpp
)
target_link_libraries(slip_hw_robotiq PUBLIC slip_hw_net slip_hw_serial slip_core slip_options Threads::Threads
  PRIVATE PkgConfig::LIBMODBUS)

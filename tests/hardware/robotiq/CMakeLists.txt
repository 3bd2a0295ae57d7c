slip_add_test(slip_hw_robotiq_tests unit
  SOURCES gripper_register_bank_test.cpp modbus_rtu_frame_test.cpp robotiq_modbus_link_test.cpp
    robotiq_modbus_server_test.cpp robotiq_register_codec_test.cpp robotiq_urcap_protocol_test.cpp
  LIBS slip_hw_robotiq)
# Debian's python3-pymodbus (an independent Modbus implementation) as the master of our server,
# and as the slave of our link over a socat pseudo-terminal pair
slip_add_test(slip_hw_robotiq_pymodbus_tests unit
  SOURCES robotiq_modbus_pymodbus_test.cpp robotiq_modbus_link_pymodbus_test.cpp
  LIBS slip_hw_robotiq)
target_compile_definitions(slip_hw_robotiq_pymodbus_tests PRIVATE
  SLIP_PYMODBUS_CLIENT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/pymodbus_client_check.py"
  SLIP_PYMODBUS_SERVER_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/pymodbus_server_check.py")
# the libFuzzer target, driven over a seeded corpus (clang builds the real fuzzer from the same file)
slip_add_test(slip_hw_modbus_fuzz_tests unit
  SOURCES modbus_fuzz_test.cpp modbus_fuzz.cpp
  LIBS slip_hw_robotiq)
# the URCap socket's link and server over 127.0.0.1
slip_add_test(slip_hw_robotiq_urcap_tests unit
  SOURCES robotiq_urcap_link_test.cpp robotiq_urcap_server_test.cpp
  LIBS slip_hw_robotiq)
# counts every heap call of the program: a test executable of its own
slip_add_test(slip_hw_robotiq_allocation_tests unit
  SOURCES robotiq_link_allocation_test.cpp
  LIBS slip_hw_robotiq)

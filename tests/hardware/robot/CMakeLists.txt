# HardwareRobot and its client-side limits on in-memory fake links (the RobotInterface contract included).
slip_add_test(slip_hardware_robot_tests unit
  SOURCES hardware_robot_test.cpp client_limits_test.cpp fake_links.cpp ${CMAKE_SOURCE_DIR}/tests/support/robot_contract.cpp
  LIBS slip_hardware slip_test_support)

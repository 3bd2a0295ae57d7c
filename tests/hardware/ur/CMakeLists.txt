slip_add_test(slip_hw_ur_tests unit
  SOURCES rtde_protocol_test.cpp rtde_field_table_test.cpp ur_control_program_test.cpp
    ur_program_executor_test.cpp rtde_server_test.cpp ur_dashboard_client_test.cpp ur_arm_link_test.cpp
  LIBS slip_hw_ur)

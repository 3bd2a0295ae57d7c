# The UR protocols: codecs on bytes, client against server on 127.0.0.1, an independent Python RTDE
# client, and the RTDE fuzz target's function over a seeded corpus (rtde_fuzz.cpp is also the
# libFuzzer target: it has no main).
slip_add_test(slip_hw_ur_tests unit
  SOURCES rtde_protocol_test.cpp rtde_field_table_test.cpp ur_control_program_test.cpp
    ur_program_executor_test.cpp rtde_server_test.cpp ur_dashboard_client_test.cpp ur_arm_link_test.cpp
    rtde_python_client_test.cpp rtde_fuzz_test.cpp rtde_fuzz.cpp
  LIBS slip_hw_ur)

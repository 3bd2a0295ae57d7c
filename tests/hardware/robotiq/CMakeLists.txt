slip_add_test(slip_hw_robotiq_tests unit
  SOURCES modbus_rtu_frame_test.cpp robotiq_modbus_link_test.cpp robotiq_register_codec_test.cpp
  LIBS slip_hw_robotiq)

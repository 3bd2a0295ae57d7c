slip_add_test(slip_hw_fingertips_tests unit
  SOURCES fingertip_protocol_test.cpp fingertip_link_test.cpp
  LIBS slip_hw_fingertips)

slip_add_test(slip_hw_serial_tests unit
  SOURCES pseudo_terminal_test.cpp serial_port_test.cpp
  LIBS slip_hw_serial)

slip_add_test(slip_hw_net_tests unit
  SOURCES tcp_stream_test.cpp tcp_listener_test.cpp
  LIBS slip_hw_net)

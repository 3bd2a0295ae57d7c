slip_add_test(slip_hw_fingertips_tests unit
  SOURCES fingertip_link_test.cpp fingertip_protocol_test.cpp fingertip_stream_server_test.cpp
  LIBS slip_hw_fingertips)
# the libFuzzer target, driven over a seeded corpus (clang builds the real fuzzer from the same file)
slip_add_test(slip_hw_fingertip_fuzz_tests unit
  SOURCES fingertip_fuzz_test.cpp fingertip_fuzz.cpp
  LIBS slip_hw_fingertips)
# counts every heap call of the program: a test executable of its own
slip_add_test(slip_hw_fingertip_allocation_tests unit
  SOURCES fingertip_link_allocation_test.cpp
  LIBS slip_hw_fingertips)

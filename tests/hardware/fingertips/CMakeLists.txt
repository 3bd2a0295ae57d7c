slip_add_test(slip_hw_fingertips_tests unit
  SOURCES fingertip_protocol_test.cpp fingertip_link_test.cpp
  LIBS slip_hw_fingertips)
# the libFuzzer target, driven over a seeded corpus (clang builds the real fuzzer from the same file)
slip_add_test(slip_hw_fingertip_fuzz_tests unit
  SOURCES fingertip_fuzz_test.cpp fingertip_fuzz.cpp
  LIBS slip_hw_fingertips)

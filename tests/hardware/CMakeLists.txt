# Tests of engine/hardware, one folder per protocol family (as the sources).
foreach(part net serial ur robotiq fingertips robot)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# The libFuzzer targets of the RTDE, Modbus and fingertip parsers, built with clang by tools/fuzz.sh
# and run from a fixed seed (a short run; `tools/fuzz.sh --runs 1000000` for the long one). Skipped
# where no clang with libFuzzer is installed.
add_test(NAME slip_hw_fuzz_seeded_run
  COMMAND bash ${CMAKE_SOURCE_DIR}/tools/fuzz.sh --runs 20000 --out ${CMAKE_BINARY_DIR}/fuzz)
set_tests_properties(slip_hw_fuzz_seeded_run PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 600)

# tools/asset_gen: generator unit tests, and the committed assets checked against a fresh run.
slip_add_test(slip_asset_gen_tests unit
  SOURCES asset_gen_test.cpp
  LIBS slip_asset_gen_lib slip_core)

add_test(NAME slip_asset_gen_check
  COMMAND slip_asset_gen --check --quiet --out ${CMAKE_SOURCE_DIR}/assets)
set_tests_properties(slip_asset_gen_check PROPERTIES LABELS unit)
add_subdirectory(slipsim)

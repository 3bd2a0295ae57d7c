# The layering the build enforces: controllers/, engine/core/ and the DPM's inference library include
# nothing of the simulator, the scenarios, the DPM's learning side, Bullet, LibTorch or HDF5; a
# controller-only program links none of them; slipsim links no LibTorch (only slipsim_train does).
set(learning_headers "")
foreach(target slip_dpm_learning slip_dpm_training)
  get_target_property(sources ${target} SOURCES)
  foreach(source ${sources})
    string(REGEX REPLACE "\\.cpp$" ".h" header ${source})
    list(APPEND learning_headers engine/dpm/${header})
  endforeach()
endforeach()
get_target_property(inference_sources slip_dpm SOURCES)
list(TRANSFORM inference_sources PREPEND engine/dpm/)
list(JOIN learning_headers " " learning_headers)
list(JOIN inference_sources " " inference_sources)
set(INCLUDES_TEST ${CMAKE_CURRENT_SOURCE_DIR}/include_layering_test.sh)
add_test(NAME slip_include_layering
  COMMAND bash ${INCLUDES_TEST} ${CMAKE_SOURCE_DIR} "${learning_headers}" "${inference_sources}")
# the check itself finds a forbidden include, direct or through a header (testdata/ breaks every rule)
add_test(NAME slip_include_layering_finds_violations
  COMMAND bash ${INCLUDES_TEST} ${CMAKE_CURRENT_SOURCE_DIR}/testdata engine/dpm/learning_only.h "")
set_tests_properties(slip_include_layering_finds_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_controller.h -> engine/core/fine.h -> engine/core/indirect.h -> engine/sim/world.h.*: 5 forbidden includes")

# a program built from the controllers alone: it steps every registered controller (the DPM from a
# plain weight file) and links no simulator, Bullet, LibTorch or HDF5 library
add_executable(slip_controller_only controller_only_main.cpp)
target_link_libraries(slip_controller_only PRIVATE slip_controllers slip_options)
add_test(NAME slip_controller_only_runs COMMAND slip_controller_only)
set(NEEDED_TEST ${CMAKE_CURRENT_SOURCE_DIR}/needed_libraries_test.sh)
set(simulator_and_learning "bullet|linearmath|torch|c10|hdf5|assimp|urdfdom")
add_test(NAME slip_controller_only_links
  COMMAND bash ${NEEDED_TEST} $<TARGET_FILE:slip_controller_only> forbid ${simulator_and_learning})
add_test(NAME slipsim_links_no_libtorch COMMAND bash ${NEEDED_TEST} $<TARGET_FILE:slipsim> forbid "torch|c10")
add_test(NAME slipsim_train_links_libtorch COMMAND bash ${NEEDED_TEST} $<TARGET_FILE:slipsim_train> require "torch")
set_tests_properties(slip_include_layering slip_include_layering_finds_violations slip_controller_only_runs
  slip_controller_only_links slipsim_links_no_libtorch slipsim_train_links_libtorch PROPERTIES LABELS unit)

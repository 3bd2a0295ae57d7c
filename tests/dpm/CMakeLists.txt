slip_add_test(slip_dpm_tests unit
  SOURCES dpm_analysis_test.cpp dpm_features_test.cpp dpm_samples_test.cpp dpm_forward_test.cpp dpm_predictor_test.cpp
          dpm_model_archive_test.cpp dpm_weight_file_test.cpp dpm_dataset_file_test.cpp dpm_dataset_reader_test.cpp
          dpm_window_set_test.cpp dpm_training_test.cpp dpm_dataset_stats_test.cpp
  LIBS slip_dpm_training slip_tactile)
slip_add_test(slip_dpm_sim_tests sim
  SOURCES dpm_collect_test.cpp
  LIBS slip_dpm_training slip_grasp_procedure slip_test_support)
# its own executable: it replaces malloc to count allocations
slip_add_test(slip_dpm_alloc_tests unit
  SOURCES dpm_predictor_alloc_test.cpp
  LIBS slip_dpm_training)
# domain randomization: the spec and generated objects (unit), the per-demo draws through collect (sim)
slip_add_test(slip_dpm_randomization_tests unit
  SOURCES domain_randomization_test.cpp
  LIBS slip_dpm_randomization slip_sim slip_test_support)
slip_add_test(slip_dpm_randomized_collect_tests sim
  SOURCES randomized_demo_factory_test.cpp
  LIBS slip_dpm_randomization slip_sim slip_test_support)

# Streaming training's memory: peak RSS of slipsim_train on 2,000 and 8,000 synthetic demos must not grow
# with the demo count (a whole load would add ~320 MiB; the script's header says what it allows); ~8 s here
add_executable(slip_dpm_synthetic_dataset dpm_synthetic_dataset.cpp)
target_link_libraries(slip_dpm_synthetic_dataset PRIVATE slip_dpm_learning slip_core slip_options)
add_test(NAME slip_dpm_stream_memory
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dpm_stream_memory_test.sh $<TARGET_FILE:slip_dpm_synthetic_dataset>
    $<TARGET_FILE:slipsim_train> 2000 8000 150 60)
set_tests_properties(slip_dpm_stream_memory PROPERTIES LABELS slow TIMEOUT 300)
# The same for slipsim analyze: its peak RSS on the balanced windows of 2,000 and 8,000 synthetic demos
add_test(NAME slip_dpm_analyze_memory
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dpm_analyze_memory_test.sh $<TARGET_FILE:slip_dpm_synthetic_dataset>
    $<TARGET_FILE:slipsim_train> $<TARGET_FILE:slipsim> 2000 8000 150 60)
set_tests_properties(slip_dpm_analyze_memory PROPERTIES LABELS slow TIMEOUT 300)

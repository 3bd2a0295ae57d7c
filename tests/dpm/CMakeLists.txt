slip_add_test(slip_dpm_tests unit
  SOURCES dpm_analysis_test.cpp dpm_features_test.cpp dpm_samples_test.cpp dpm_forward_test.cpp dpm_predictor_test.cpp
          dpm_model_archive_test.cpp dpm_weight_file_test.cpp dpm_dataset_file_test.cpp
  LIBS slip_dpm_training)
slip_add_test(slip_dpm_sim_tests sim
  SOURCES dpm_collect_test.cpp
  LIBS slip_dpm_training slip_grasp_procedure slip_test_support)
# its own executable: it replaces malloc to count allocations
slip_add_test(slip_dpm_alloc_tests unit
  SOURCES dpm_predictor_alloc_test.cpp
  LIBS slip_dpm_training)

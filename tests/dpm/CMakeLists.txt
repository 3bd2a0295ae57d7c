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
# domain randomization: the spec and generated objects (unit), the per-demo draws through collect (sim)
slip_add_test(slip_dpm_randomization_tests unit
  SOURCES domain_randomization_test.cpp
  LIBS slip_dpm_randomization slip_sim slip_test_support)
slip_add_test(slip_dpm_randomized_collect_tests sim
  SOURCES randomized_demo_factory_test.cpp
  LIBS slip_dpm_randomization slip_sim slip_test_support)

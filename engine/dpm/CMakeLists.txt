# slip_dpm: the Deep Predictive Model (datasets in HDF5, windowing/balancing, the LibTorch network and its
# training, MC-dropout analysis) and its allocation-free Eigen inference for controllers.
add_library(slip_dpm
  dpm_analysis.cpp
  dpm_collect.cpp
  dpm_dataset_file.cpp
  dpm_demonstration.cpp
  dpm_features.cpp
  dpm_forward.cpp
  dpm_model_file.cpp
  dpm_predictor.cpp
  dpm_samples.cpp
  dpm_torch_net.cpp
  dpm_training.cpp
)
target_link_libraries(slip_dpm PUBLIC slip_core Eigen3::Eigen slip_options
  PRIVATE slip_scenario slip_torch slip_hdf5 fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)

# The Deep Predictive Model in three libraries, so that a process links only what it uses.
# slip_dpm: inference for controllers: the model, its plain weight file, the allocation-free Eigen
# forward pass with the MC-dropout belief, the streaming predictor, the features (the taxels or the pads'
# patch moments). No LibTorch, HDF5 or simulator.
add_library(slip_dpm
  dpm_features.cpp
  dpm_forward.cpp
  dpm_predictor.cpp
  dpm_weight_file.cpp
  patch_moments.cpp
)
target_link_libraries(slip_dpm PUBLIC slip_core Eigen3::Eigen slip_options
  PRIVATE slip_tactile fmt::fmt nlohmann_json::nlohmann_json)
# slip_dpm_learning: demonstrations collected on the slip rig, the HDF5 dataset, windowing/balancing/
# split, the MC-dropout analysis. The simulator and HDF5, no LibTorch (collect and analyze train nothing).
add_library(slip_dpm_learning
  dpm_analysis.cpp
  dpm_collect.cpp
  dpm_dataset_file.cpp
  dpm_dataset_index.cpp
  dpm_dataset_reader.cpp
  dpm_dataset_stats.cpp
  dpm_demonstration.cpp
  dpm_samples.cpp
  dpm_sharded_collect.cpp
  randomization_attrs.cpp
  dpm_window_set.cpp
)
target_link_libraries(slip_dpm_learning PUBLIC slip_dpm slip_core slip_scale Eigen3::Eigen slip_options
  PRIVATE slip_scenario slip_hdf5 fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
# slip_dpm_randomization: domain randomization for collect: the spec, generated objects (written with
# tools/asset_gen's URDF, mesh and sidecar writers) and the per-demonstration draws.
add_library(slip_dpm_randomization
  domain_randomization.cpp
  randomized_demo_factory.cpp
  randomized_objects.cpp
  shared_object_pool.cpp
)
target_link_libraries(slip_dpm_randomization PUBLIC slip_dpm_learning slip_core slip_options
  PRIVATE slip_asset_gen_lib slip_sim slip_grasp_procedure slip_config fmt::fmt)
# slip_dpm_training: the LibTorch network, its training and the LibTorch archive; linked by
# slipsim_train, the tests and the benchmark only.
add_library(slip_dpm_training
  dpm_model_archive.cpp
  dpm_torch_net.cpp
  dpm_training.cpp
)
target_link_libraries(slip_dpm_training PUBLIC slip_dpm_learning slip_dpm slip_torch slip_options
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)

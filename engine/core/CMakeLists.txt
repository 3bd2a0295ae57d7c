# slip_core: types, errors, kinematics, interfaces. Depends on Eigen only.
add_library(slip_core
  config_error.cpp
  mesh_mass_properties.cpp
  pivot_model.cpp
  ur_kinematics.cpp
)
target_link_libraries(slip_core PUBLIC Eigen3::Eigen slip_options)

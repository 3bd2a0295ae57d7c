# slip_tactile: the Robotiq tactile fingertip model (static taxel arrays + dynamic channels) from pad
# contact geometry and forces. Depends on slip_core and Eigen only (no Bullet).
add_library(slip_tactile
  dynamic_channel.cpp
  gaussian_source.cpp
  pad_contact_input.cpp
  tactile_sensor.cpp
  tactile_settings.cpp
  tactile_settings_loader.cpp
  taxel_forces.cpp
  taxel_layout.cpp
)
target_link_libraries(slip_tactile PUBLIC slip_core Eigen3::Eigen slip_options PRIVATE slip_config yaml-cpp)

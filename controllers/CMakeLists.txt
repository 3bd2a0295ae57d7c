# slip_grasp_procedure: the paper's grasp procedure and the free-slip controller (engine/core only),
# also run by the simulator's free-slip experiments (engine/scenario).
add_library(slip_grasp_procedure common/free_slip_controller.cpp common/grasp_procedure.cpp)
target_link_libraries(slip_grasp_procedure PUBLIC slip_core slip_options)

# slip_controllers: the built-in controllers (one folder each) and their registry. Compiled against
# engine/core and the DPM's inference library (slip_dpm) only: no simulator, scenarios, Bullet,
# LibTorch or HDF5 (tests/layering checks the includes and a controller-only program's libraries).
add_library(slip_controllers
  builtin_controllers.cpp
  centrifugal_whip/centrifugal_whip_controller.cpp
  common/stopper.cpp
  dpm_stopper/dpm_model_cache.cpp
  dpm_stopper/dpm_stopper.cpp
  dynamic_common/in_hand_estimator.cpp
  hold_orientation/hold_orientation_controller.cpp
  keyboard/keyboard_controller.cpp
  oracle_stopper/oracle_stopper.cpp
  timed_stopper/timed_stopper.cpp
)
target_link_libraries(slip_controllers PUBLIC slip_grasp_procedure slip_core slip_dpm slip_options)

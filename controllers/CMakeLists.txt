# slip_controllers: the built-in controllers (one folder each) and their registry. Compiled against
# engine/core (and engine/dpm for the learned ones), never engine/sim.
add_library(slip_controllers
  builtin_controllers.cpp
  common/grasp_procedure.cpp
  common/stopper.cpp
  dpm_stopper/dpm_model_cache.cpp
  dpm_stopper/dpm_stopper.cpp
  keyboard/keyboard_controller.cpp
  oracle_stopper/oracle_stopper.cpp
  timed_stopper/timed_stopper.cpp
)
target_link_libraries(slip_controllers PUBLIC slip_core slip_dpm slip_options)

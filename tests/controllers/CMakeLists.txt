# Controller tests: the contract over every registered controller and each controller's logic.
slip_add_test(slip_controller_tests unit
  SOURCES builtin_controllers_test.cpp common/grasp_procedure_test.cpp common/median_window_test.cpp
          dpm_stopper/dpm_stopper_test.cpp
          keyboard/keyboard_controller_test.cpp oracle_stopper/oracle_stopper_test.cpp
          timed_stopper/timed_stopper_test.cpp
  LIBS slip_controllers)
slip_add_test(slip_dynamic_controller_tests scene
  SOURCES centrifugal_whip/centrifugal_whip_controller_test.cpp dynamic_common/dynamic_controller_contract_test.cpp
          dynamic_common/in_hand_estimator_test.cpp
          hold_orientation/hold_orientation_controller_test.cpp
  LIBS slip_controllers slip_scenario)

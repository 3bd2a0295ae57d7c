# Controller tests: the contract over every registered controller and each controller's logic.
slip_add_test(slip_controller_tests unit
  SOURCES builtin_controllers_test.cpp common/grasp_procedure_test.cpp dpm_stopper/dpm_stopper_test.cpp
          keyboard/keyboard_controller_test.cpp oracle_stopper/oracle_stopper_test.cpp
          timed_stopper/timed_stopper_test.cpp
  LIBS slip_controllers)

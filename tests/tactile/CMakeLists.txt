slip_add_test(slip_tactile_tests unit
  SOURCES taxel_layout_test.cpp taxel_forces_test.cpp dynamic_channel_test.cpp gaussian_source_test.cpp
          tactile_sensor_test.cpp tactile_settings_loader_test.cpp
  LIBS slip_tactile)

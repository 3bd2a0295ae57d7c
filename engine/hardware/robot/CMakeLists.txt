# slip_hardware: HardwareRobot, the three device links composed into a RobotInterface, and the
# bridge's client-side limits. Links engine/core and the protocol libraries only (no Bullet).
add_library(slip_hardware hardware_robot.cpp client_limits.cpp)
target_link_libraries(slip_hardware PUBLIC slip_core PRIVATE slip_options)

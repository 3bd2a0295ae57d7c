# slip_hardware: HardwareRobot, the three device links composed into a RobotInterface, and the
# bridge's client-side limits; with the protocol libraries whose links it is built from (UR, Robotiq
# gripper, fingertips). engine/core and those only (no Bullet).
add_library(slip_hardware hardware_robot.cpp client_limits.cpp)
target_link_libraries(slip_hardware PUBLIC slip_core slip_hw_ur slip_hw_robotiq slip_hw_fingertips PRIVATE slip_options)

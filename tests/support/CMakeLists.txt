# Test helpers shared by several test programs: the scripted fake robot.
add_library(slip_test_support STATIC scripted_robot.cpp)
target_link_libraries(slip_test_support PUBLIC slip_core PRIVATE slip_options)

# the fake robot against the RobotInterface contract (robot_contract.cpp is compiled into each
# program that instantiates the contract: it defines the allocation counter)
slip_add_test(slip_support_tests unit
  SOURCES scripted_robot_test.cpp robot_contract.cpp
  LIBS slip_test_support)

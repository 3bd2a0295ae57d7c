#pragma once
// The RobotInterface contract (engine/core/robot_interface.h) as a parameterized GoogleTest suite that
// every implementation instantiates: SimRobot, the scripted fake, later the hardware bridge on a
// loopback fake.
//
//   INSTANTIATE_TEST_SUITE_P(SimRobot, RobotContractTest, ::testing::Values(RobotContractCase{...}),
//                            RobotContractName);
//
// robot_contract.cpp holds the tests and defines the allocation counter (allocation_counter.h): add it
// to the SOURCES of the test program and include allocation_counter.h nowhere else in that program.

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <ostream>
#include <string>

#include "engine/core/robot_interface.h"

namespace slip::testing_support {

struct RobotContractCase {
  std::string name;                                               ///< the instantiation's label
  /// A fresh, unconnected robot whose episode ends with kFinished within `max_ticks` reads when it is
  /// sent Hold every tick.
  std::function<std::unique_ptr<RobotInterface>()> make;
  /// A fresh, unconnected robot that returns kFailed within `max_ticks` reads while it is sent a
  /// full gripper close every tick (a broken link, blown-up physics).
  std::function<std::unique_ptr<RobotInterface>()> make_failing;
  int max_ticks = 1000;
  double time_tolerance = 1e-9;                                   ///< [s] per-tick clock advance
  /// Heap allocations a Read + Write pair may make: 0 for anything that talks to hardware. A
  /// simulator whose physics step allocates states its measured figure here, so it cannot grow
  /// unnoticed.
  long allocations_per_tick = 0;
};

/// Prints a case by its name (test listings and ctest names show it instead of raw bytes).
inline void PrintTo(const RobotContractCase& c, std::ostream* out) { *out << c.name; }

class RobotContractTest : public ::testing::TestWithParam<RobotContractCase> {};

/// Names the instantiated tests after RobotContractCase::name.
std::string RobotContractName(const ::testing::TestParamInfo<RobotContractCase>& info);

}  // namespace slip::testing_support

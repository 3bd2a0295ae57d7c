#pragma once
// The RobotInterface contract (engine/core/robot_interface.h) as a parameterized GoogleTest suite that
// every implementation instantiates: SimRobot, the scripted fake, later the hardware bridge on a
// loopback fake.
//
//   INSTANTIATE_TEST_SUITE_P(SimRobot, RobotContractTest, ::testing::Values(RobotContractCase{...}),
//                            RobotContractName);
//
// robot_contract.cpp holds the tests and defines the allocation counters (allocation_counter.h for
// operator new, heap_call_counter.h for malloc and its kin): add it to the SOURCES of the test program
// and include those headers nowhere else in that program. Read and Write allocate nothing, for every
// implementation: after Connect a Write + Read pair makes no heap call at all.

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
};

/// Prints a case by its name (test listings and ctest names show it instead of raw bytes).
inline void PrintTo(const RobotContractCase& c, std::ostream* out) { *out << c.name; }

class RobotContractTest : public ::testing::TestWithParam<RobotContractCase> {};

/// Names the instantiated tests after RobotContractCase::name.
std::string RobotContractName(const ::testing::TestParamInfo<RobotContractCase>& info);

}  // namespace slip::testing_support

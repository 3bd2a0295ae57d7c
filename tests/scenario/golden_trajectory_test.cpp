// Pinned golden trajectory hashes: a cross-build determinism check in the spirit of Box2D's
// determinism test. One plain scene and one slip scene run for a few simulated seconds and their
// bit-exact trajectory hash (the one `slipsim run` prints) must equal the value pinned here, so a
// compiler, flag, library or platform that changes one bit of the physics is caught.
//
// When the physics changes on purpose (the solver, contact or gripper model, the grasp procedure,
// an asset, the tactile model), re-pin: run
//   build/release/tools/slipsim/slipsim run scenes/basics/basics_arm_hold.yaml
//   build/release/tools/slipsim/slipsim run scenes/slip/slip_train_b.yaml --duration-s 3
// (or read the value a failing test prints), write it into the constant below, and say in the
// commit message why the trajectory changed. Pinned with the Release preset, g++ 12.2 on x86-64,
// Debian 12's Bullet 3.24 (double).

#include <gtest/gtest.h>

#include <cstdint>
#include <iomanip>
#include <sstream>
#include <string>

#include "engine/scenario/scene_run.h"
#include "engine/scenario/slip_procedure.h"
#include "engine/scenario/slip_trajectory_hash.h"
#include "slip_build_info.h"

namespace slip {
namespace {

// scenes/basics/basics_arm_hold.yaml, its whole 2 s (re-pin: see the top of this file)
constexpr std::uint64_t kArmHoldHash = 0x3f032d5ec64eb2b7ull;
// scenes/slip/slip_train_b.yaml with 3 s of free slip after the slope (re-pin: see the top of this file)
constexpr std::uint64_t kSlipTrainBHash = 0xe395edfa91b0e158ull;

std::string Hex(std::uint64_t v) {
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << v;
  return out.str();
}

std::string Advice(const std::string& what, std::uint64_t got, const std::string& constant) {
  return what + ": trajectory hash " + Hex(got) + " differs from the pinned value. If the physics changed on "
         "purpose, set " + constant + " in tests/scenario/golden_trajectory_test.cpp to 0x" + Hex(got) +
         "ull (see the comment at its top); if not, something changed the simulation bit for bit (compiler "
         "flags such as FMA contraction, a library version, an unseeded random number).";
}

TEST(GoldenTrajectoryTest, PlainSceneArmHold) {
  const SceneConfig config = LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/basics/basics_arm_hold.yaml");
  const RunSummary s = SceneRun(config).Run();
  ASSERT_FALSE(s.failed) << s.failure;
  EXPECT_EQ(s.trajectory_hash, kArmHoldHash) << Advice("basics_arm_hold (2 s)", s.trajectory_hash, "kArmHoldHash");
}

TEST(GoldenTrajectoryTest, SlipSceneTrainB) {
  SceneConfig config = LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/slip/slip_train_b.yaml");
  config.slip->seconds = 3.0;  // as `slipsim run ... --duration-s 3`
  const SlipResult r = RunSlip(SlipRigFromScene(config), SlipProcedureFromScene(config));
  ASSERT_FALSE(r.failed) << r.failure;
  const std::uint64_t h = SlipTrajectoryHash(r);
  EXPECT_EQ(h, kSlipTrainBHash) << Advice("slip_train_b (3 s)", h, "kSlipTrainBHash");
}

}  // namespace
}  // namespace slip

#include "engine/core/controller_registry.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/core/config_error.h"

namespace slip {
namespace {

class Fixed : public Controller {
 public:
  explicit Fixed(int position) : position_(position) {}
  ControllerInfo Info() const override { return {"fixed", 100.0, false}; }
  void Reset(const RobotDescription&, const Observation&) override {}
  Command Step(const Observation&) noexcept override {
    return Command::Gripper(static_cast<std::uint8_t>(position_), 0, 0);
  }

 private:
  int position_;
};

ControllerRegistry Registry() {
  ControllerRegistry r;
  r.Register("fixed", "writes one position", [](const ControllerParams& p) {
    return std::make_unique<Fixed>(p.Integer("position", 0, 0, 255));
  });
  r.Register("another", "also fixed", [](const ControllerParams&) { return std::make_unique<Fixed>(1); });
  return r;
}

TEST(ControllerRegistryTest, CreatesByNameWithParameters) {
  const ControllerRegistry r = Registry();
  auto c = r.Create("fixed", ControllerParams({{"position", "42"}}, "test"));
  EXPECT_EQ(c->Step(Observation{}).gripper_position, 42);
  EXPECT_EQ(r.Names(), (std::vector<std::string>{"another", "fixed"}));
  EXPECT_EQ(r.Description("fixed"), "writes one position");
}

TEST(ControllerRegistryTest, UnknownNameListsTheKnownOnes) {
  const ControllerRegistry r = Registry();
  try {
    r.Create("dpm", ControllerParams({}, "scene.yaml"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "scene.yaml: unknown controller 'dpm' (known: another, fixed)");
  }
}

TEST(ControllerRegistryTest, UnknownParameterIsRejected) {
  const ControllerRegistry r = Registry();
  EXPECT_THROW(r.Create("fixed", ControllerParams({{"posiiton", "1"}}, "test")), ConfigError);
}

TEST(ControllerRegistryTest, DuplicateNamesAreAProgrammingError) {
  ControllerRegistry r = Registry();
  EXPECT_THROW(r.Register("fixed", "", {}), std::logic_error);
}

}  // namespace
}  // namespace slip

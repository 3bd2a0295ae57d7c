#include "engine/core/controller_params.h"

#include <gtest/gtest.h>

#include "engine/core/config_error.h"

namespace slip {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerParamsTest, TypedValuesAndFallbacks) {
  ControllerParams p({{"target_deg", "75.5"}, {"lookahead", "12"}, {"band", "on"}, {"model", "m.pt"}}, "s.yaml");
  EXPECT_DOUBLE_EQ(p.Number("target_deg", 90.0, 0.0, 180.0), 75.5);
  EXPECT_EQ(p.Integer("lookahead", 19, 0, 19), 12);
  EXPECT_TRUE(p.Flag("band", false));
  EXPECT_EQ(p.Text("model", ""), "m.pt");
  EXPECT_DOUBLE_EQ(p.Number("absent", 3.0, 0.0, 10.0), 3.0);
  EXPECT_NO_THROW(p.RejectUnread("x"));
}

TEST(ControllerParamsTest, BadValuesNameTheSourceAndKey) {
  ControllerParams p({{"lookahead", "20"}, {"target_deg", "ninety"}, {"band", "maybe"}, {"n", "1.5"}}, "s.yaml");
  EXPECT_EQ(ErrorOf([&] { p.Integer("lookahead", 19, 0, 19); }),
            "s.yaml: controller parameter 'lookahead': 20 is outside [0, 19]");
  EXPECT_EQ(ErrorOf([&] { p.Number("target_deg", 90, 0, 180); }),
            "s.yaml: controller parameter 'target_deg': 'ninety' is not a number");
  EXPECT_EQ(ErrorOf([&] { p.Flag("band", false); }), "s.yaml: controller parameter 'band': 'maybe' is not true/false");
  EXPECT_EQ(ErrorOf([&] { p.Integer("n", 0, 0, 9); }), "s.yaml: controller parameter 'n': '1.5' is not an integer");
}

TEST(ControllerParamsTest, UnreadKeyIsATypo) {
  ControllerParams p({{"lookahed", "3"}}, "--param");
  p.Integer("lookahead", 19, 0, 19);
  EXPECT_EQ(ErrorOf([&] { p.RejectUnread("dpm_stopper"); }),
            "--param: unknown parameter 'lookahed' for controller 'dpm_stopper'");
}

TEST(ControllerParamsTest, AssignmentsOverride) {
  ControllerParams p({{"a", "1"}}, "--param");
  p.SetFromAssignment("a=2");
  p.SetFromAssignment("b=x=y");
  EXPECT_EQ(p.Text("a", ""), "2");
  EXPECT_EQ(p.Text("b", ""), "x=y");
  EXPECT_EQ(ErrorOf([&] { p.SetFromAssignment("novalue"); }), "--param: 'novalue': expected key=value");
}

}  // namespace
}  // namespace slip

#include "engine/core/config_error.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace slip {
namespace {

const ErrorSite kElbowSite{"a.urdf", 12, "joint", "elbow"};

TEST(ConfigErrorTest, FormatsAllParts) {
  EXPECT_EQ(FormatConfigError(kElbowSite, "unknown type 'hinge'", "use revolute"),
            "a.urdf:12: joint 'elbow': unknown type 'hinge': use revolute");
}

TEST(ConfigErrorTest, OmitsUnknownLine) {
  const ErrorSite site{"a.urdf", 0, "joint", "elbow"};
  EXPECT_EQ(FormatConfigError(site, "unknown type 'hinge'", "use revolute"),
            "a.urdf: joint 'elbow': unknown type 'hinge': use revolute");
}

TEST(ConfigErrorTest, OmitsEmptyElement) {
  const ErrorSite site{"a.urdf", 12, "", ""};
  EXPECT_EQ(FormatConfigError(site, "unknown type 'hinge'", "use revolute"),
            "a.urdf:12: unknown type 'hinge': use revolute");
}

TEST(ConfigErrorTest, OmitsEmptyName) {
  const ErrorSite site{"a.urdf", 12, "joint", ""};
  EXPECT_EQ(FormatConfigError(site, "unknown type 'hinge'", "use revolute"),
            "a.urdf:12: joint: unknown type 'hinge': use revolute");
}

TEST(ConfigErrorTest, OmitsEmptyHint) {
  EXPECT_EQ(FormatConfigError(kElbowSite, "unknown type 'hinge'", ""),
            "a.urdf:12: joint 'elbow': unknown type 'hinge'");
}

TEST(ConfigErrorTest, ThrowCarriesFormattedMessage) {
  try {
    ThrowConfigError(kElbowSite, "unknown type 'hinge'", "use revolute");
    FAIL() << "ThrowConfigError returned";
  } catch (const ConfigError& error) {
    EXPECT_STREQ(error.what(), "a.urdf:12: joint 'elbow': unknown type 'hinge': use revolute");
  }
  // a ConfigError is a std::runtime_error, so generic handlers catch it too
  EXPECT_THROW(ThrowConfigError(kElbowSite, "p", "h"), std::runtime_error);
}

}  // namespace
}  // namespace slip

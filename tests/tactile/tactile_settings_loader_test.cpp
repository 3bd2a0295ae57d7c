// Sensor files: the asset equals the built-in defaults, units convert, errors are exact one-liners.

#include <gtest/gtest.h>

#include <string>

#include "engine/core/config_error.h"
#include "engine/tactile/tactile_settings_loader.h"
#include "tests/support/temp_dir.h"
#include "slip_build_info.h"

namespace slip {
namespace {

const std::string kHead = "format: slipsim-tactile-1\n";
const std::string kLayout = "layout:\n  rows: 7\n  cols: 4\n  pitch_mm: [5.5, 5.357142857142857]\n";

class TactileSettingsLoaderTest : public ::testing::Test {
 protected:
  std::string File(const std::string& text) { return dir_.Write("sensors/tactile.yaml", text); }
  std::string Error(const std::string& text) {
    const std::string file = File(text);
    try {
      LoadTactileSettings(file);
    } catch (const ConfigError& e) {
      std::string what = e.what();
      if (what.rfind(file, 0) == 0) what = "FILE" + what.substr(file.size());
      return what;
    }
    return "no error";
  }
  testing::TempDir dir_;
};

TEST_F(TactileSettingsLoaderTest, AssetHoldsTheBuiltInDefaults) {
  const TactileSettings a = LoadTactileSettings(std::string(SLIP_SOURCE_DIR) + "/" + kRobotiqTactileFile);
  const TactileSettings d;
  EXPECT_EQ(a.layout.rows, d.layout.rows);
  EXPECT_EQ(a.layout.cols, d.layout.cols);
  for (int i = 0; i < kTaxelsPerPad; ++i) EXPECT_NEAR((a.layout.centre[i] - d.layout.centre[i]).norm(), 0.0, 1e-15);
  EXPECT_EQ(a.elastomer.model, d.elastomer.model);
  EXPECT_DOUBLE_EQ(a.elastomer.stiffness, d.elastomer.stiffness);
  EXPECT_DOUBLE_EQ(a.elastomer.contact_reach, d.elastomer.contact_reach);
  EXPECT_EQ(a.elastomer.spread_kernel, d.elastomer.spread_kernel);
  EXPECT_DOUBLE_EQ(a.counts.baseline, d.counts.baseline);
  EXPECT_DOUBLE_EQ(a.counts.baseline_spread, d.counts.baseline_spread);
  EXPECT_DOUBLE_EQ(a.counts.gain, d.counts.gain);
  EXPECT_DOUBLE_EQ(a.counts.noise_sigma, d.counts.noise_sigma);
  EXPECT_DOUBLE_EQ(a.dynamic.force_highpass_hz, d.dynamic.force_highpass_hz);
  EXPECT_DOUBLE_EQ(a.dynamic.force_gain, d.dynamic.force_gain);
  EXPECT_DOUBLE_EQ(a.dynamic.slip_gain, d.dynamic.slip_gain);
  EXPECT_DOUBLE_EQ(a.dynamic.patch_radius, d.dynamic.patch_radius);
  EXPECT_DOUBLE_EQ(a.dynamic.texture_low_hz, d.dynamic.texture_low_hz);
  EXPECT_DOUBLE_EQ(a.dynamic.texture_high_hz, d.dynamic.texture_high_hz);
  EXPECT_DOUBLE_EQ(a.dynamic.noise_sigma, d.dynamic.noise_sigma);
  EXPECT_DOUBLE_EQ(a.frame_rate_hz, d.frame_rate_hz);
  EXPECT_DOUBLE_EQ(a.static_refresh_hz, d.static_refresh_hz);
  EXPECT_DOUBLE_EQ(a.input_rate_hz, d.input_rate_hz);
}

TEST_F(TactileSettingsLoaderTest, ReadsValuesInTheirUnits) {
  const TactileSettings s = LoadTactileSettings(File(
      kHead + "layout:\n  rows: 4\n  cols: 7\n  pitch_mm: [5, 6]\n"
              "elastomer:\n  model: linear\n  stiffness: 3.0e4\n  contact_reach_mm: 0.5\n"
              "static:\n  gain_counts_per_n: 80\n"
              "dynamic:\n  patch_radius_mm: 4\n  texture_band_hz: [30, 300]\n"
              "timing:\n  static_refresh_hz: 60\n  input_rate_hz: 2000\n"));
  EXPECT_EQ(s.layout.rows, 4);
  EXPECT_EQ(s.layout.cols, 7);
  EXPECT_NEAR(s.layout.centre[0].x(), -0.015, 1e-15);
  EXPECT_NEAR(s.layout.centre[0].y(), -0.009, 1e-15);
  EXPECT_EQ(s.elastomer.model, IndentationModel::kLinear);
  EXPECT_DOUBLE_EQ(s.elastomer.stiffness, 3.0e4);
  EXPECT_DOUBLE_EQ(s.elastomer.contact_reach, 0.0005);
  EXPECT_DOUBLE_EQ(s.counts.gain, 80.0);
  EXPECT_DOUBLE_EQ(s.counts.baseline, TactileSettings{}.counts.baseline);  // untouched keys keep defaults
  EXPECT_DOUBLE_EQ(s.dynamic.patch_radius, 0.004);
  EXPECT_DOUBLE_EQ(s.dynamic.texture_low_hz, 30.0);
  EXPECT_DOUBLE_EQ(s.dynamic.texture_high_hz, 300.0);
  EXPECT_DOUBLE_EQ(s.static_refresh_hz, 60.0);
  EXPECT_DOUBLE_EQ(s.input_rate_hz, 2000.0);
}

TEST_F(TactileSettingsLoaderTest, ReadsExplicitCentres) {
  std::string centres = "  centres_mm: [";
  for (int i = 0; i < kTaxelsPerPad; ++i) centres += (i ? ", [" : "[") + std::to_string(i) + ", -1]";
  const TactileSettings s = LoadTactileSettings(File(kHead + "layout:\n  rows: 7\n  cols: 4\n" + centres + "]\n"));
  EXPECT_NEAR(s.layout.centre[27].x(), 0.027, 1e-15);
  EXPECT_NEAR(s.layout.centre[27].y(), -0.001, 1e-15);
}

TEST_F(TactileSettingsLoaderTest, MissingKeysAreNamed) {
  EXPECT_EQ(Error(kHead), "FILE:1: key 'layout': missing in 'sensor': see assets/sensors/robotiq_tactile_4x7.yaml");
  EXPECT_EQ(Error(kHead + "layout:\n  cols: 4\n  pitch_mm: [5.5, 5.4]\n"),
            "FILE:3: key 'rows': missing in 'layout': see assets/sensors/robotiq_tactile_4x7.yaml");
  EXPECT_EQ(Error(kHead + "layout:\n  rows: 7\n  cols: 4\n"),
            "FILE:3: key 'pitch_mm': missing in 'layout': see assets/sensors/robotiq_tactile_4x7.yaml");
  EXPECT_EQ(Error(kLayout), "FILE:1: key 'format': missing in 'sensor': see assets/sensors/robotiq_tactile_4x7.yaml");
}

TEST_F(TactileSettingsLoaderTest, WrongTypesAreNamed) {
  EXPECT_EQ(Error(kHead + "layout:\n  rows: seven\n  cols: 4\n  pitch_mm: [5.5, 5.4]\n"),
            "FILE:3: key 'rows': not an integer: give a whole number");
  EXPECT_EQ(Error(kHead + kLayout + "static:\n  gain_counts_per_n: lots\n"),
            "FILE:7: key 'gain_counts_per_n': not a number: give a plain decimal number");
  EXPECT_EQ(Error(kHead + "layout:\n  rows: 7\n  cols: 4\n  pitch_mm: 5.5\n"),
            "FILE:5: key 'pitch_mm': expected a list of 2 numbers: e.g. [5.5, 5.357]");
  EXPECT_EQ(Error(kHead + kLayout + "elastomer:\n  spread_kernel: [1, 2, 3]\n"),
            "FILE:7: key 'spread_kernel': expected a list of 9 numbers: "
            "e.g. [0.03, 0.1, 0.03, 0.1, 1, 0.1, 0.03, 0.1, 0.03]");
  EXPECT_EQ(Error(kHead + kLayout + "dynamic: 5\n"),
            "FILE:6: key 'dynamic': expected a map: see assets/sensors/robotiq_tactile_4x7.yaml");
  EXPECT_EQ(Error(kHead + kLayout + "elastomer:\n  model: neo-hookean\n"),
            "FILE:7: key 'model': unknown model 'neo-hookean': use hertz or linear");
}

TEST_F(TactileSettingsLoaderTest, UnknownKeysAreNamedWithTheChoices) {
  EXPECT_EQ(Error(kHead + "layout:\n  rows: 7\n  colz: 4\n"),
            "FILE:4: key 'colz': unknown key in 'layout': expected one of centres_mm, cols, pitch_mm, rows");
  EXPECT_EQ(Error(kHead + kLayout + "statik: {}\n"),
            "FILE:6: key 'statik': unknown key in 'sensor': expected one of description, dynamic, elastomer, "
            "format, layout, name, static, timing");
  EXPECT_EQ(Error(kHead + kLayout + "timing:\n  frame_hz: 100\n"),
            "FILE:7: key 'frame_hz': unknown key in 'timing': expected one of frame_rate_hz, input_rate_hz, "
            "static_refresh_hz");
}

TEST_F(TactileSettingsLoaderTest, ValuesOutOfRangeAreNamed) {
  EXPECT_EQ(Error(kHead + "layout:\n  rows: 6\n  cols: 4\n  pitch_mm: [5.5, 5.4]\n"),
            "FILE:3: key 'rows': rows x cols = 24 taxels: the frame format has 28 per pad (7 rows x 4 cols)");
  EXPECT_EQ(Error(kHead + "layout:\n  rows: 7\n  cols: 4\n  pitch_mm: [5.5, 0]\n"),
            "FILE:5: key 'pitch_mm': value 0 out of range: must be > 0");
  EXPECT_EQ(Error(kHead + kLayout + "static:\n  noise_sigma_counts: -1\n"),
            "FILE:7: key 'noise_sigma_counts': value -1 out of range: must be >= 0");
  EXPECT_EQ(Error(kHead + kLayout + "static:\n  baseline_counts: 70000\n"),
            "FILE:7: key 'baseline_counts': value 70000 out of range: must lie in [0, 65535]");
  EXPECT_EQ(Error(kHead + kLayout + "timing:\n  frame_rate_hz: 2000\n"),
            "FILE:7: key 'frame_rate_hz': value 2000 out of range: must lie in (0, 1000]");
  EXPECT_EQ(Error(kHead + kLayout + "dynamic:\n  texture_band_hz: [400, 50]\n"),
            "FILE:7: key 'texture_band_hz': low edge not below high edge: give [low, high]");
  EXPECT_EQ(Error(kHead + kLayout + "elastomer:\n  spread_kernel: [0, 0, 0, 0, 0, 0, 0, 0, 0]\n"),
            "FILE:7: key 'spread_kernel': centre weight is 0: the taxel itself needs a weight > 0");
  EXPECT_EQ(Error("format: slipsim-tactile-9\n" + kLayout),
            "FILE:1: key 'format': unsupported format 'slipsim-tactile-9': expected slipsim-tactile-1");
}

TEST_F(TactileSettingsLoaderTest, BadFilesAreNamed) {
  // the middle part is yaml-cpp's own wording
  const std::string malformed = Error(kHead + "layout: [\n");
  EXPECT_EQ(malformed.rfind("FILE:3: malformed YAML: ", 0), 0u) << malformed;
  EXPECT_NE(malformed.find(": check indentation and syntax"), std::string::npos) << malformed;
  const std::string missing = dir_.Path("none.yaml");
  try {
    LoadTactileSettings(missing);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": sensor file not found: check the path");
  }
}

}  // namespace
}  // namespace slip

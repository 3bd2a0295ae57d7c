#include "engine/hardware/ur/ur_control_program.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/core/config_error.h"

namespace slip::hw {
namespace {

TEST(UrControlProgramTest, TheTextIsAUrScriptFunction) {
  const std::string text = GenerateUrControlProgram({});
  EXPECT_EQ(text.rfind("def slipsim_control():\n", 0), 0u);
  EXPECT_EQ(text.substr(text.size() - 4), "end\n");
  EXPECT_NE(text.find("  # slipsim control program v1\n"), std::string::npos);
  EXPECT_NE(text.find("servoj(slip_target, t=slip_servoj_time, lookahead_time=slip_lookahead_time, gain=slip_gain)"),
            std::string::npos);
  EXPECT_NE(text.find("read_input_integer_register(25)"), std::string::npos);
  EXPECT_NE(text.find("read_input_float_register(29)"), std::string::npos);
  EXPECT_NE(text.find("write_output_integer_register(24, 2)"), std::string::npos);
  EXPECT_NE(text.find("stopj(slip_stop_deceleration)"), std::string::npos);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.find('\t'), std::string::npos);
}

TEST(UrControlProgramTest, ParametersRoundTrip) {
  UrControlProgramParams p;
  p.servoj_time_s = 0.002;
  p.lookahead_time_s = 0.03;
  p.gain = 1200;
  p.stop_deceleration = 2.5;
  p.watchdog_cycles = 7;
  p.register_base = 0;
  const std::string text = GenerateUrControlProgram(p);
  EXPECT_NE(text.find("  slip_servoj_time = 0.002\n"), std::string::npos);
  EXPECT_NE(text.find("read_input_integer_register(1)"), std::string::npos);
  UrControlProgramParams back;
  std::string why;
  ASSERT_TRUE(ParseUrControlProgram(text, back, why)) << why;
  EXPECT_EQ(back.servoj_time_s, 0.002);
  EXPECT_EQ(back.lookahead_time_s, 0.03);
  EXPECT_EQ(back.gain, 1200.0);
  EXPECT_EQ(back.stop_deceleration, 2.5);
  EXPECT_EQ(back.watchdog_cycles, 7);
  EXPECT_EQ(back.register_base, 0);
}

TEST(UrControlProgramTest, CrLfLineEndsAreAccepted) {
  std::string text = GenerateUrControlProgram({});
  std::string crlf;
  for (char c : text) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  UrControlProgramParams p;
  std::string why;
  EXPECT_TRUE(ParseUrControlProgram(crlf, p, why)) << why;
}

TEST(UrControlProgramTest, AnEditedProgramIsNotRecognised) {
  std::string text = GenerateUrControlProgram({});
  const std::size_t at = text.find("stopj(slip_stop_deceleration)");
  text.replace(at, 5, "movej");
  UrControlProgramParams p;
  std::string why;
  EXPECT_FALSE(ParseUrControlProgram(text, p, why));
  EXPECT_NE(why.find("differs from the generated control program v1"), std::string::npos) << why;
}

TEST(UrControlProgramTest, OutOfRangeParametersInTheTextAreRejected) {
  std::string text = GenerateUrControlProgram({});
  const std::size_t at = text.find("slip_gain = 300.0");
  text.replace(at, 17, "slip_gain = 5000.0");
  UrControlProgramParams p;
  std::string why;
  EXPECT_FALSE(ParseUrControlProgram(text, p, why));
  EXPECT_NE(why.find("gain"), std::string::npos) << why;
}

TEST(UrControlProgramTest, OtherProgramsAreNotRecognised) {
  UrControlProgramParams p;
  std::string why;
  EXPECT_FALSE(ParseUrControlProgram("def x():\n  movej([0,0,0,0,0,0])\nend\n", p, why));
  EXPECT_NE(why.find("not the bridge's control program"), std::string::npos);
  EXPECT_FALSE(ParseUrControlProgram("", p, why));
  std::string truncated = GenerateUrControlProgram({});
  truncated.resize(truncated.size() / 2);
  EXPECT_FALSE(ParseUrControlProgram(truncated, p, why));
}

TEST(UrControlProgramTest, ValidationNamesTheParameter) {
  UrControlProgramParams p;
  p.lookahead_time_s = 0.25;
  try {
    ValidateUrControlProgramParams(p);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("lookahead_time_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.03..0.2"), std::string::npos) << e.what();
  }
  p = {};
  p.register_base = 43;
  EXPECT_THROW(ValidateUrControlProgramParams(p), ConfigError);
  p = {};
  p.watchdog_cycles = 0;
  EXPECT_THROW(ValidateUrControlProgramParams(p), ConfigError);
  p = {};
  p.gain = 99;
  EXPECT_THROW(GenerateUrControlProgram(p), ConfigError);
}

}  // namespace
}  // namespace slip::hw

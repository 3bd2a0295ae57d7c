// Progress output: a live line on a terminal, plain rate-limited lines into a log.

#include "tools/slipsim/progress_line.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace slip::cli {
namespace {

std::string Written(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string out;
  for (int c; (c = std::fgetc(f)) != EOF;) out += static_cast<char>(c);
  return out;
}

int Count(const std::string& s, char c) { return static_cast<int>(std::count(s.begin(), s.end(), c)); }

TEST(ProgressLineTest, IntoALogPlainLinesAtMostOnePerIntervalAndTheLastOfEachLabel) {
  std::FILE* f = std::tmpfile();
  {
    ProgressLine p(f, false, 3600.0);
    for (int i = 1; i <= 240; ++i) p.Update("evaluate: trials", i, 240);
    for (int i = 1; i <= 5; ++i) p.Update("evaluate: calibration", i, 7);  // stops early: Finish writes its last state
  }
  const std::string out = Written(f);
  std::fclose(f);
  EXPECT_EQ(Count(out, '\r'), 0) << out;
  EXPECT_EQ(Count(out, '\n'), 2) << out;
  EXPECT_EQ(out.rfind("evaluate: trials: 240/240 (100%), ", 0), 0u) << out;
  EXPECT_NE(out.find("\nevaluate: calibration: 5/7 (71%), "), std::string::npos) << out;
}

TEST(ProgressLineTest, IntoALogEveryUpdateWhenTheIntervalIsZero) {
  std::FILE* f = std::tmpfile();
  {
    ProgressLine p(f, false, 0.0);
    for (int i = 1; i <= 3; ++i) p.Update("collect", i, 3, "demos");
  }
  const std::string out = Written(f);
  std::fclose(f);
  EXPECT_EQ(Count(out, '\n'), 3) << out;
  EXPECT_NE(out.find("collect: 2/3 (66%), "), std::string::npos) << out;
  EXPECT_NE(out.find("s, demos\n"), std::string::npos) << out;
}

TEST(ProgressLineTest, OnATerminalOneLiveLineEndedOnce) {
  std::FILE* f = std::tmpfile();
  {
    ProgressLine p(f, true, 5.0);
    for (int i = 1; i <= 100; ++i) p.Update("render", i, 100);
    p.Finish();
  }
  const std::string out = Written(f);
  std::fclose(f);
  EXPECT_GE(Count(out, '\r'), 1);
  EXPECT_EQ(Count(out, '\n'), 1) << out;
  EXPECT_NE(out.find("100/100"), std::string::npos);
}

}  // namespace
}  // namespace slip::cli

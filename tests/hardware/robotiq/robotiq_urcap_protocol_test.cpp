#include "engine/hardware/robotiq/robotiq_urcap_protocol.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace slip::hw {
namespace {

std::string Answer(const std::string& line, GripperRegisterBank& bank, UrcapLineError* error = nullptr) {
  char out[64];
  std::size_t n = 0;
  const UrcapLineError e = AnswerUrcapLine(line, bank, out, sizeof(out), n);
  if (error != nullptr) *error = e;
  return std::string(out, n);
}

TEST(RobotiqUrcapProtocolTest, SetLineOfARequest) {
  RobotiqGripperRequest r;
  r.r_pr = 200;
  r.r_sp = 10;
  r.r_fr = 30;
  char out[64];
  const std::size_t n = FormatUrcapSet(r, out, sizeof(out));
  EXPECT_EQ(std::string(out, n), "SET POS 200 SPE 10 FOR 30 GTO 1\n");
  r.r_act = 0;
  EXPECT_EQ(std::string(out, FormatUrcapSet(r, out, sizeof(out))), "SET ACT 0\n");
  EXPECT_EQ(FormatUrcapSet(r, out, 5), 0u);
}

TEST(RobotiqUrcapProtocolTest, ParsesAnswerLines) {
  UrcapVarValue v;
  ASSERT_EQ(ParseUrcapVarLine("POS 123", v), UrcapLineError::kNone);
  EXPECT_STREQ(v.name, "POS");
  EXPECT_EQ(v.value, 123);
  ASSERT_EQ(ParseUrcapVarLine("FLT 11\r", v), UrcapLineError::kNone);
  EXPECT_EQ(v.value, 11);
  EXPECT_EQ(ParseUrcapVarLine("STA ?", v), UrcapLineError::kUnreadable);
  EXPECT_EQ(ParseUrcapVarLine("STA 256", v), UrcapLineError::kOutOfRange);
  EXPECT_EQ(ParseUrcapVarLine("STA", v), UrcapLineError::kMalformed);
  EXPECT_EQ(ParseUrcapVarLine("sta 3", v), UrcapLineError::kMalformed);
  EXPECT_EQ(ParseUrcapVarLine("STA 3 4", v), UrcapLineError::kMalformed);
  EXPECT_EQ(ParseUrcapVarLine("STA -1", v), UrcapLineError::kMalformed);
  RobotiqGripperStatus s;
  ASSERT_EQ(ParseUrcapVarLine("OBJ 2", v), UrcapLineError::kNone);
  ASSERT_EQ(ApplyUrcapStatusVar(v, s), UrcapLineError::kNone);
  EXPECT_EQ(s.g_obj, 2);
  ASSERT_EQ(ParseUrcapVarLine("SPE 2", v), UrcapLineError::kNone);
  EXPECT_EQ(ApplyUrcapStatusVar(v, s), UrcapLineError::kUnknownVariable);
}

TEST(RobotiqUrcapProtocolTest, ServerSetsSeveralVariablesInOneLine) {
  GripperRegisterBank bank;
  EXPECT_EQ(Answer("SET ACT 1", bank), "ack");
  EXPECT_EQ(bank.Request().r_act, 1);
  EXPECT_EQ(Answer("SET POS 200 SPE 10 FOR 30 GTO 1", bank), "ack");
  const RobotiqGripperRequest r = bank.Request();
  EXPECT_EQ(r.r_act, 1);
  EXPECT_EQ(r.r_gto, 1);
  EXPECT_EQ(r.r_pr, 200);
  EXPECT_EQ(r.r_sp, 10);
  EXPECT_EQ(r.r_fr, 30);
  EXPECT_EQ(bank.request_writes(), 2u);
  EXPECT_EQ(Answer("SET ATR 1 ARD 1", bank), "ack");
  EXPECT_EQ(bank.RequestBytes()[0], 0x39);
  EXPECT_EQ(Answer("GET ARD", bank), "ARD 1\n");
  EXPECT_EQ(Answer("GET SPE", bank), "SPE 10\n");
  EXPECT_EQ(Answer("GET SID", bank), "SID 9\n");
}

TEST(RobotiqUrcapProtocolTest, ServerAnswersStatusVariables) {
  GripperRegisterBank bank;
  RobotiqGripperStatus s;
  s.g_act = 1;
  s.g_gto = 1;
  s.g_sta = 3;
  s.g_obj = 2;
  s.g_flt = 0x0B;
  s.g_pr = 255;
  s.g_po = 189;
  bank.SetStatus(s, 7);
  EXPECT_EQ(Answer("GET STA", bank), "STA 3\n");
  EXPECT_EQ(Answer("GET OBJ", bank), "OBJ 2\n");
  EXPECT_EQ(Answer("GET FLT", bank), "FLT 11\n");
  EXPECT_EQ(Answer("GET PRE", bank), "PRE 255\n");
  EXPECT_EQ(Answer("GET POS", bank), "POS 189\n");
  EXPECT_EQ(Answer("GET GTO\r", bank), "GTO 1\n");
  EXPECT_EQ(Answer("GET ACT", bank), "ACT 1\n");
  EXPECT_EQ(Answer("GET COU", bank), "COU 7\n");
}

TEST(RobotiqUrcapProtocolTest, BadLinesChangeNothingAndGetNoAnswer) {
  GripperRegisterBank bank;
  UrcapLineError e;
  EXPECT_EQ(Answer("SET POS 10 XYZ 1", bank, &e), "");
  EXPECT_EQ(e, UrcapLineError::kUnknownVariable);
  EXPECT_EQ(Answer("SET POS 300", bank, &e), "");
  EXPECT_EQ(e, UrcapLineError::kOutOfRange);
  EXPECT_EQ(Answer("SET STA 3", bank, &e), "");  // status is read-only
  EXPECT_EQ(e, UrcapLineError::kUnknownVariable);
  EXPECT_EQ(Answer("SET POS", bank, &e), "");
  EXPECT_EQ(e, UrcapLineError::kMalformed);
  EXPECT_EQ(Answer("SET", bank, &e), "");
  EXPECT_EQ(e, UrcapLineError::kMalformed);
  EXPECT_EQ(Answer("HELLO", bank, &e), "");
  EXPECT_EQ(e, UrcapLineError::kMalformed);
  EXPECT_EQ(Answer("GET XYZ", bank, &e), "");
  EXPECT_EQ(e, UrcapLineError::kUnknownVariable);
  EXPECT_EQ(bank.request_writes(), 0u);
  EXPECT_STREQ(UrcapLineErrorName(UrcapLineError::kOutOfRange), "value outside 0..255");
}

TEST(RobotiqUrcapProtocolTest, SplitterOverAnyChunkingSkipsEmptyAndDropsOverlong) {
  const std::string stream = "GET STA\nGET POS\n\nSET ACT 1\n" + std::string(300, 'A') + "\nGET OBJ\n";
  for (std::size_t chunk : {std::size_t{1}, std::size_t{4}, stream.size()}) {
    UrcapLineSplitter s;
    std::vector<std::string> lines;
    int errors = 0;
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
      s.Feed(stream.data() + i, std::min(chunk, stream.size() - i), [&](std::string_view l) { lines.emplace_back(l); },
             [&](UrcapLineError e) {
               EXPECT_EQ(e, UrcapLineError::kTooLong);
               ++errors;
             });
    }
    EXPECT_EQ(lines, (std::vector<std::string>{"GET STA", "GET POS", "SET ACT 1", "GET OBJ"})) << chunk;
    EXPECT_EQ(errors, 1);
    EXPECT_TRUE(s.pending().empty());
  }
}

}  // namespace
}  // namespace slip::hw

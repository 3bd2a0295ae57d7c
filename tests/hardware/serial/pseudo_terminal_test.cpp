#include "engine/hardware/serial/pseudo_terminal.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include "engine/hardware/serial/fd_io.h"

namespace slip::hw {
namespace {

TEST(PseudoTerminalTest, SlavePathIsATerminal) {
  PseudoTerminal pty;
  ASSERT_TRUE(pty.is_open());
  EXPECT_EQ(pty.slave_path().rfind("/dev/pts/", 0), 0u) << pty.slave_path();
  const int fd = open(pty.slave_path().c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0);
  EXPECT_TRUE(isatty(fd));
  close(fd);
}

TEST(PseudoTerminalTest, NoClientMeansTimeoutNotHangUp) {
  PseudoTerminal pty;
  std::uint8_t b[8];
  EXPECT_EQ(pty.Read(b, sizeof(b), 0.02), 0);
  // a client that came and went leaves the master usable
  const int fd = open(pty.slave_path().c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(write(fd, "ab", 2), 2);
  close(fd);
  ASSERT_EQ(pty.Read(b, sizeof(b), 1.0), 2);
  EXPECT_EQ(b[0], 'a');
  EXPECT_EQ(pty.Read(b, sizeof(b), 0.02), 0);
}

TEST(PseudoTerminalTest, WriteWithoutReaderTimesOutOnceFull) {
  PseudoTerminal pty;
  std::uint8_t block[4096] = {};
  bool full = false;
  for (int i = 0; i < 1000 && !full; ++i) full = !pty.Write(block, sizeof(block), 0.01);
  EXPECT_TRUE(full);
}

TEST(PseudoTerminalTest, PendingCountsWhatTheClientHasNotRead) {
  PseudoTerminal pty;
  EXPECT_EQ(pty.PendingToClient(), 0);
  const std::uint8_t b[5] = {1, 2, 3, 4, 5};
  ASSERT_TRUE(pty.Write(b, sizeof(b), 1.0));
  for (int i = 0; i < 100 && pty.PendingToClient() < 5; ++i) usleep(1000);
  EXPECT_EQ(pty.PendingToClient(), 5);
}

TEST(PseudoTerminalTest, LowLatencyRequestIsRefusedHarmlessly) {
  // a pseudo-terminal has no driver latency to lower: refused, and the line still works
  PseudoTerminal pty;
  const int fd = open(pty.slave_path().c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0);
  EXPECT_FALSE(RequestLowLatency(fd));
  ASSERT_EQ(write(fd, "z", 1), 1);
  std::uint8_t b[2];
  EXPECT_EQ(pty.Read(b, sizeof(b), 1.0), 1);
  close(fd);
  EXPECT_FALSE(RequestLowLatency(-1));
}

TEST(PseudoTerminalTest, ClosedPairFails) {
  PseudoTerminal pty;
  pty.Close();
  std::uint8_t b[1] = {0};
  EXPECT_EQ(pty.Read(b, 1, 0.0), -1);
  EXPECT_FALSE(pty.Write(b, 1, 0.0));
  EXPECT_EQ(pty.PendingToClient(), -1);
}

}  // namespace
}  // namespace slip::hw

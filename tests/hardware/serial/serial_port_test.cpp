#include "engine/hardware/serial/serial_port.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <string>

#include "engine/hardware/hardware_links.h"
#include "engine/hardware/serial/pseudo_terminal.h"

namespace slip::hw {
namespace {

std::string OpenError(const std::string& path) {
  SerialPort port;
  try {
    port.Open(path);
  } catch (const HardwareError& e) {
    return e.what();
  }
  return "";
}

TEST(SerialPortTest, MissingDeviceIsOneLineNamingThePath) {
  const std::string msg = OpenError("/dev/does-not-exist-slipsim");
  EXPECT_EQ(msg, "serial /dev/does-not-exist-slipsim: open: No such file or directory");
}

TEST(SerialPortTest, NotATerminalIsRefused) {
  EXPECT_EQ(OpenError("/dev/null"), "serial /dev/null: not a terminal device");
}

TEST(SerialPortTest, UnsupportedBaudRateIsRefused) {
  PseudoTerminal pty;
  SerialPort port;
  try {
    port.Open(pty.slave_path(), 12345);
    FAIL() << "no error";
  } catch (const HardwareError& e) {
    EXPECT_NE(std::string(e.what()).find("unsupported baud rate 12345"), std::string::npos) << e.what();
  }
}

TEST(SerialPortTest, SecondOpenerIsRefused) {
  PseudoTerminal pty;
  SerialPort first;
  first.Open(pty.slave_path());
  EXPECT_EQ(OpenError(pty.slave_path()), "serial " + pty.slave_path() + ": held by another process");
  first.Close();
  EXPECT_EQ(OpenError(pty.slave_path()), "");
}

TEST(SerialPortTest, BytesBothWaysRawWithoutEcho) {
  PseudoTerminal pty;
  SerialPort port;
  port.Open(pty.slave_path());
  ASSERT_TRUE(port.is_open());
  // every byte value passes unchanged (no CR/LF mapping, no flow-control characters)
  std::uint8_t all[256];
  for (int i = 0; i < 256; ++i) all[i] = static_cast<std::uint8_t>(i);
  ASSERT_TRUE(port.Write(all, sizeof(all), 1.0));
  std::uint8_t got[256];
  std::size_t n = 0;
  while (n < sizeof(got)) {
    const long r = pty.Read(got + n, sizeof(got) - n, 1.0);
    ASSERT_GT(r, 0);
    n += static_cast<std::size_t>(r);
  }
  for (int i = 0; i < 256; ++i) EXPECT_EQ(got[i], i);
  ASSERT_TRUE(pty.Write(all, sizeof(all), 1.0));
  n = 0;
  while (n < sizeof(got)) {
    const long r = port.Read(got + n, sizeof(got) - n, 1.0);
    ASSERT_GT(r, 0);
    n += static_cast<std::size_t>(r);
  }
  for (int i = 0; i < 256; ++i) EXPECT_EQ(got[i], i);
  // no echo: the master reads nothing back of what it wrote
  EXPECT_EQ(pty.Read(got, sizeof(got), 0.05), 0);
}

TEST(SerialPortTest, ReadTimesOutWithZero) {
  PseudoTerminal pty;
  SerialPort port;
  port.Open(pty.slave_path());
  std::uint8_t b[4];
  EXPECT_EQ(port.Read(b, sizeof(b), 0.02), 0);
}

TEST(SerialPortTest, MasterClosedReadsAsDeviceGone) {
  PseudoTerminal pty;
  SerialPort port;
  port.Open(pty.slave_path());
  pty.Close();
  std::uint8_t b[4];
  errno = 0;
  EXPECT_EQ(port.Read(b, sizeof(b), 1.0), -1);
  EXPECT_EQ(errno, EIO);
}

TEST(SerialPortTest, ClosedPortFailsWithoutCrash) {
  SerialPort port;
  std::uint8_t b[1] = {0};
  EXPECT_EQ(port.Read(b, 1, 0.0), -1);
  EXPECT_FALSE(port.Write(b, 1, 0.0));
}

}  // namespace
}  // namespace slip::hw

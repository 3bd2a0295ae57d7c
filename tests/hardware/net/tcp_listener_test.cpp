#include "engine/hardware/net/tcp_listener.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/hardware/hardware_links.h"

namespace slip::hw {
namespace {

TEST(TcpListenerTest, PortZeroPicksAFreePort) {
  TcpListener a = TcpListener::Bind("127.0.0.1", 0);
  TcpListener b = TcpListener::Bind("127.0.0.1", 0);
  EXPECT_NE(a.port(), 0);
  EXPECT_NE(a.port(), b.port());
}

TEST(TcpListenerTest, AcceptTimesOutWithoutError) {
  TcpListener l = TcpListener::Bind("127.0.0.1", 0);
  TcpStream s;
  EXPECT_FALSE(l.Accept(s, 0.02));
  EXPECT_STREQ(l.error(), "");
  EXPECT_FALSE(s.is_open());
}

TEST(TcpListenerTest, AcceptsSeveralClients) {
  TcpListener l = TcpListener::Bind("127.0.0.1", 0);
  TcpStream c1 = TcpStream::Connect("127.0.0.1", l.port(), 3.0);
  TcpStream c2 = TcpStream::Connect("127.0.0.1", l.port(), 3.0);
  TcpStream s1, s2;
  EXPECT_TRUE(l.Accept(s1, 3.0));
  EXPECT_TRUE(l.Accept(s2, 3.0));
  EXPECT_TRUE(s1.is_open() && s2.is_open());
}

TEST(TcpListenerTest, PortInUseIsOneLine) {
  TcpListener a = TcpListener::Bind("127.0.0.1", 0);
  try {
    TcpListener::Bind("127.0.0.1", a.port());
    FAIL();
  } catch (const HardwareError& e) {
    EXPECT_NE(std::string(e.what()).find("bind: Address already in use"), std::string::npos) << e.what();
  }
}

TEST(TcpListenerTest, NonNumericAddressIsRejected) {
  EXPECT_THROW(TcpListener::Bind("localhost", 0), HardwareError);
}

TEST(TcpListenerTest, ClosedListenerDoesNotAccept) {
  TcpListener l = TcpListener::Bind("127.0.0.1", 0);
  l.Close();
  TcpStream s;
  EXPECT_FALSE(l.Accept(s, 0.0));
  EXPECT_NE(std::string(l.error()).find("not listening"), std::string::npos);
}

}  // namespace
}  // namespace slip::hw

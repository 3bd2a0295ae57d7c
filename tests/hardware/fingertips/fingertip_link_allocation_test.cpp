// After Connect the fingertip path allocates nothing: Latest on the caller's side, and the reader
// thread and the server's Publish while frames stream (every heap call of the process counts).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "engine/hardware/fingertips/fingertip_link.h"
#include "engine/hardware/fingertips/fingertip_stream_server.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/heap_call_counter.h"

namespace slip::hw {
namespace {

TEST(FingertipLinkAllocationTest, StreamingAndLatestAllocateNothing) {
  FingertipStreamServer server;
  FingertipLinkConfig c;
  c.device = server.device_path();
  FingertipLink link(c);
  link.Connect();
  while (!server.streaming()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  TactileFrame sent;
  TactileFrame got;
  bool fresh = false;
  server.Publish(sent);  // first set through every path before counting
  while (link.counters().frames < 1) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(link.Latest(got, fresh));
  const long news = testing_support::Allocations();
  const long heap = testing_support::HeapCalls();
  int fresh_frames = 0;
  for (int i = 0; i < 200; ++i) {
    sent.d[0] = static_cast<std::int16_t>(i);
    server.Publish(sent);
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
    while (link.counters().frames < static_cast<std::uint64_t>(i + 2) && std::chrono::steady_clock::now() < end) {
      std::this_thread::yield();
    }
    ASSERT_TRUE(link.Latest(got, fresh));
    if (fresh) ++fresh_frames;
  }
  EXPECT_EQ(testing_support::Allocations() - news, 0);
  EXPECT_EQ(testing_support::HeapCalls() - heap, 0);
  EXPECT_EQ(fresh_frames, 200);
  EXPECT_EQ(got.d[0], 199);
}

}  // namespace
}  // namespace slip::hw

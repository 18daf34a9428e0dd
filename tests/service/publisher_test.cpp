// The publisher: small messages in order, frames latest-wins, and the
// caller never waits for the network.
#include <gtest/gtest.h>

#include <chrono>

#include "publisher.hpp"
#include "service_test_support.hpp"

namespace smps::service {
namespace {

using namespace std::chrono_literals;
using testing::RecordingBus;

FrameSnapshot frame_number(long n, std::uint32_t particles = 100) {
  FrameSnapshot frame;
  frame.run_id = "r";
  frame.frame = n;
  frame.count = particles;
  frame.columns.push_back({"x", std::vector<float>(particles, 1.0f), {}, {}});
  return frame;
}

TEST(Publisher, SmallMessagesGoOutInOrder) {
  RecordingBus bus;
  Publisher publisher(bus, Channels::for_prefix("T"));
  for (int i = 0; i < 100; ++i) {
    v1::Reply reply;
    reply.set_request_id(i);
    publisher.send(publisher.channels().reply, reply);
  }
  ASSERT_TRUE(publisher.flush(2s));
  const auto replies = bus.decoded<v1::Reply>("T_REPLY");
  ASSERT_EQ(replies.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(replies[i].request_id(), static_cast<unsigned>(i));
}

TEST(Publisher, ASlowBusDropsOlderFramesNotTheCaller) {
  // Each publish takes 20 ms; offering 50 frames must not take 50 x 20 ms.
  RecordingBus bus(20ms);
  Publisher publisher(bus, Channels::for_prefix("T"));
  const auto start = std::chrono::steady_clock::now();
  for (long n = 0; n < 50; ++n) publisher.offer_frame(frame_number(n), 60000);
  const auto offering = std::chrono::steady_clock::now() - start;
  EXPECT_LT(offering, 200ms);  // one frame's publish at most, with room for a loaded machine
  ASSERT_TRUE(publisher.flush(5s));
  const auto frames = bus.decoded<v1::Frame>("T_FRAME");
  ASSERT_FALSE(frames.empty());
  EXPECT_LT(frames.size(), 50u);
  EXPECT_EQ(frames.back().frame(), 49);  // the newest always goes out
  for (std::size_t i = 1; i < frames.size(); ++i) EXPECT_GT(frames[i].frame(), frames[i - 1].frame());
  const auto stats = publisher.stats();
  EXPECT_EQ(stats.frames_published + stats.frames_dropped, 50u);
}

TEST(Publisher, RepliesOvertakeWaitingFrames) {
  RecordingBus bus(2ms);
  Publisher publisher(bus, Channels::for_prefix("T"));
  publisher.offer_frame(frame_number(0, 20000), 8192);  // ~10 chunks, ~20 ms
  std::this_thread::sleep_for(5ms);                       // frame 0 is going out
  publisher.offer_frame(frame_number(1, 20000), 8192);    // waits in the mailbox
  v1::Reply reply;
  reply.set_request_id(1);
  publisher.send(publisher.channels().reply, reply);
  ASSERT_TRUE(publisher.flush(20s));
  // The reply goes out before any chunk of the frame that was waiting.
  const auto all = bus.all();
  std::size_t reply_at = all.size(), first_chunk_of_1 = all.size();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].channel == "T_REPLY") reply_at = i;
    v1::Frame f;
    if (all[i].channel == "T_FRAME" && f.ParseFromString(all[i].data) && f.frame() == 1)
      first_chunk_of_1 = std::min(first_chunk_of_1, i);
  }
  ASSERT_LT(first_chunk_of_1, all.size());
  EXPECT_LT(reply_at, first_chunk_of_1);
}

TEST(Publisher, StopSendsWhatIsQueued) {
  RecordingBus bus;
  {
    Publisher publisher(bus, Channels::for_prefix("T"));
    v1::LogLine line;
    line.set_message("bye");
    publisher.send(publisher.channels().log, line);
    publisher.stop();
  }
  EXPECT_EQ(bus.decoded<v1::LogLine>("T_LOG").size(), 1u);
}

}  // namespace
}  // namespace smps::service

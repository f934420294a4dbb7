// The messages between a run and its viewer window, over a real socket pair: each kind round
// trips, a frame is dropped rather than queued while the window has not taken the last one (a
// send never blocks), the other end's hang-up is seen, and a corrupt length is refused.
#include "sessions/viewer_protocol.h"

#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace ohprl::viewer {
namespace {

struct Pair {
  Pair() {
    int fds[2];
    EXPECT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
    run = std::make_unique<Channel>(fds[0]);
    window = std::make_unique<Channel>(fds[1]);
  }
  std::unique_ptr<Channel> run, window;
};

TEST(ViewerProtocol, EveryMessageRoundTrips) {
  Pair p;
  Frame f;
  f.tick = 42;
  f.qpos = {0.1, -0.2, 0.3};
  f.mocap = {1, 2, 3, 1, 0, 0, 0};
  f.status = "step\nepisode";
  f.status_values = "42\n3";
  f.takeover = true;
  Region g;
  g.cell = 0.01;
  g.centres = {0.5f, 0.0f, 0.1f, 0.51f, 0.0f, 0.1f};
  g.labels = {1, 2};
  std::bitset<kKeyCount> keys;
  keys.set(265);
  keys.set(32);
  ASSERT_TRUE(p.run->send(MessageType::region, encode(g)));
  ASSERT_TRUE(p.run->send(MessageType::frame, encode(f), true));
  ASSERT_TRUE(p.window->send(MessageType::keys, encode(keys)));

  const auto region = p.window->receive(1000);
  ASSERT_TRUE(region);
  ASSERT_EQ(region->type, MessageType::region);
  const Region h = decode_region(region->payload);
  EXPECT_EQ(h.cell, 0.01);
  EXPECT_EQ(h.centres, g.centres);
  EXPECT_EQ(h.labels, g.labels);
  const auto frame = p.window->receive(1000);
  ASSERT_TRUE(frame);
  const Frame e = decode_frame(frame->payload);
  EXPECT_EQ(e.tick, 42u);
  EXPECT_EQ(e.qpos, f.qpos);
  EXPECT_EQ(e.mocap, f.mocap);
  EXPECT_EQ(e.status, f.status);
  EXPECT_EQ(e.status_values, f.status_values);
  EXPECT_TRUE(e.takeover);
  const auto k = p.run->receive(1000);
  ASSERT_TRUE(k);
  EXPECT_EQ(decode_keys(k->payload), keys);
  EXPECT_FALSE(p.run->receive(0));  // nothing more
}

TEST(ViewerProtocol, FramesAreDroppedWhileTheWindowIsBehindAndNothingBlocks) {
  Pair p;
  Frame f;
  f.qpos.assign(200000, 1.0);  // 1.6 MB: more than a socket buffer holds
  const std::vector<std::uint8_t> big = encode(f);
  ASSERT_TRUE(p.run->send(MessageType::frame, big, true));   // queued, partly written
  EXPECT_FALSE(p.run->send(MessageType::frame, big, true));  // the window took nothing yet
  EXPECT_EQ(p.run->dropped(), 1u);
  // the window reads: the first frame arrives whole, and the next send goes out again
  std::optional<Message> m;
  for (int i = 0; i < 100 && !m; ++i) {
    p.run->flush();
    m = p.window->receive(10);
  }
  ASSERT_TRUE(m);
  EXPECT_EQ(decode_frame(m->payload).qpos.size(), 200000u);
  ASSERT_TRUE(p.run->flush(1000));
  f.qpos.assign(3, 2.0);
  EXPECT_TRUE(p.run->send(MessageType::frame, encode(f), true));
  EXPECT_FALSE(p.window->receive(1000) == std::nullopt);
}

TEST(ViewerProtocol, AHangUpIsSeenAndSendsAfterItFailQuietly) {
  Pair p;
  p.window.reset();  // the window closed
  EXPECT_FALSE(p.run->receive(100));
  EXPECT_TRUE(p.run->closed());
  EXPECT_FALSE(p.run->send(MessageType::frame, encode(Frame{}), true));  // no SIGPIPE either
}

TEST(ViewerProtocol, ACorruptMessageIsRefused) {
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
  Channel c(fds[0]);
  const std::uint32_t header[2] = {10, 0xffffffffu};  // a frame of 4 GB
  ASSERT_EQ(::write(fds[1], header, sizeof(header)), static_cast<ssize_t>(sizeof(header)));
  EXPECT_THROW(c.receive(100), std::runtime_error);
  EXPECT_THROW(decode_frame({1, 2, 3}), std::runtime_error);  // cut short
  Region g;
  g.centres = {1, 2, 3};
  EXPECT_THROW(decode_region(encode(g)), std::runtime_error);  // 3 coordinates, no label
  ::close(fds[1]);
}

}  // namespace
}  // namespace ohprl::viewer

// The messages between a run and its viewer window, over a real socket pair: each kind round
// trips, a frame is dropped rather than queued while the window has not taken the last one (a
// send never blocks), the other end's hang-up is seen, and a corrupt length is refused. And the
// unsafe region's boxes: they cover exactly its cells, at its resolution and at the display's.
#include "sessions/viewer_protocol.h"

#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "engine/core/random.h"
#include "sessions/region_boxes.h"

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

namespace ohprl::viewer {
namespace {

// the coarse cells a set of boxes covers, each with its label: index = floor((x - low) / cell)
std::map<std::array<int, 3>, std::uint8_t> covered(const std::vector<RegionBox>& boxes, double low,
                                                   double cell) {
  std::map<std::array<int, 3>, std::uint8_t> cells;
  for (const RegionBox& b : boxes) {
    std::array<int, 3> from{}, to{};
    for (std::size_t a = 0; a < 3; ++a) {
      from[a] = static_cast<int>(std::lround((b.centre[a] - b.half_size[a] - low) / cell));
      to[a] = static_cast<int>(std::lround((b.centre[a] + b.half_size[a] - low) / cell));
    }
    for (int x = from[0]; x < to[0]; ++x) {
      for (int y = from[1]; y < to[1]; ++y) {
        for (int z = from[2]; z < to[2]; ++z) {
          EXPECT_TRUE(cells.emplace(std::array<int, 3>{x, y, z}, b.label).second)
              << "two boxes cover one cell";
        }
      }
    }
  }
  return cells;
}

TEST(RegionBoxes, CoverExactlyTheCellsWithFewBoxesAtTheFineAndTheCoarseResolution) {
  RandomStream rng(7);
  Region region;
  region.cell = 0.01;
  std::map<std::array<int, 3>, std::uint8_t> fine, coarse;
  for (int z = 0; z < 4; ++z) {
    for (int y = 0; y < 20; ++y) {
      for (int x = 0; x < 30; ++x) {
        const bool slab = z < 2;                 // a table's inflated top: full layers
        const bool keep_out = x > 10 && x < 15;  // a keep-out band through it
        if (!slab && !keep_out && rng.uniform() > 0.3) continue;  // sparse cells above
        const std::uint8_t label = keep_out ? 2 : 1;
        // cell centres at 0.005 + 0.01 i, as a grid whose bounds start at 0
        region.centres.insert(region.centres.end(),
                              {0.005f + 0.01f * x, 0.005f + 0.01f * y, 0.005f + 0.01f * z});
        region.labels.push_back(label);
        fine[{x, y, z}] = label;
        std::uint8_t& c = coarse[{x / 2, y / 2, z / 2}];
        c = std::max(c, label);
      }
    }
  }
  const std::vector<RegionBox> exact = merge_cells(region);
  EXPECT_EQ(covered(exact, 0.0, 0.01), fine);
  EXPECT_LT(exact.size(), region.labels.size() / 5);
  const std::vector<RegionBox> drawn = merge_cells(region, 0.02);
  EXPECT_EQ(covered(drawn, 0.0, 0.02), coarse);  // the keep-out label wins a shared coarse cell
  EXPECT_LT(drawn.size(), exact.size());
  EXPECT_TRUE(merge_cells(Region{}).empty());
}

}  // namespace
}  // namespace ohprl::viewer

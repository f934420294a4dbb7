// Training the own encoder on labels: on synthetic pictures of a bright square at a random place
// (and the same square mirrored in a second camera), the held-out R^2 of its position is near 1
// after a few epochs, and far from it for an untrained encoder's keypoints; the same seed trains
// the same encoder; with map_grid the head reads the maps' cell means too, and learns a square's
// brightness through them; datasets too small or inconsistent are refused.
#include "systems/vision/encoder_training.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "engine/core/random.h"
#include "systems/vision/frozen_encoder.h"

namespace ohprl::testing {
namespace {

EncoderDataset squares(std::size_t samples, std::uint64_t seed) {
  EncoderDataset d;
  d.width = d.height = 24;
  d.cameras = 2;
  d.label_names = {"x", "y"};
  RandomStream rng(seed);
  const std::size_t size = 24 * 24 * 3;
  d.images.resize(samples * 2 * size);
  for (std::size_t i = 0; i < samples; ++i) {
    const int x = static_cast<int>(rng.uniform(3, 19)), y = static_cast<int>(rng.uniform(3, 19));
    for (int c = 0; c < 2; ++c) {
      std::uint8_t* image = d.images.data() + (i * 2 + c) * size;
      const int cx = c == 0 ? x : 23 - x;
      for (int py = 0; py < 24; ++py) {
        for (int px = 0; px < 24; ++px) {
          const bool inside = std::abs(px - cx) <= 2 && std::abs(py - y) <= 2;
          for (int ch = 0; ch < 3; ++ch) {
            image[(py * 24 + px) * 3 + ch] =
                static_cast<std::uint8_t>(inside ? 230 - 20 * ch : rng.uniform(10, 50));
          }
        }
      }
    }
    d.labels.push_back(x);
    d.labels.push_back(y);
  }
  return d;
}

EncoderTrainingSettings small_settings() {
  EncoderTrainingSettings s;
  s.name = "squares";
  s.layers = {{8, 5, 2, 2, true}, {8, 3, 1, 1, false}};
  s.epochs = 6;
  s.batch = 16;
  s.learning_rate = 3e-3;
  s.random_shift = 0;  // the labels are positions: a shift would move them
  return s;
}

TEST(EncoderTraining, LearnsWhereTheSquareIsOnHeldOutPictures) {
  const EncoderDataset data = squares(500, 1);
  EncoderReport report;
  std::vector<double> losses;
  const nn::ConvEncoder encoder =
      train_encoder(data, small_settings(), report, [&](int, double l) { losses.push_back(l); });
  ASSERT_EQ(report.labels.size(), 2u);
  EXPECT_FALSE(encoder.head().has_value());  // a head across two cameras reads no one image
  EXPECT_EQ(report.holdout_samples, 75u);
  EXPECT_EQ(losses.size(), 6u);
  EXPECT_LT(losses.back(), 0.5 * losses.front());
  for (const EncoderReport::Label& l : report.labels) {
    EXPECT_GT(l.r2, 0.9) << l.name;
    EXPECT_LT(l.rmse, 1.5) << l.name << " (pixels; the positions spread over 16)";
  }
  EXPECT_EQ(encoder.spec().name, "squares");
  EXPECT_EQ(encoder.outputs(), 16);

  // the untrained encoder (no epochs): its random keypoints and a head fitted by nothing
  EncoderTrainingSettings none = small_settings();
  none.epochs = 0;
  EncoderReport untrained;
  (void)train_encoder(data, none, untrained);
  EXPECT_LT(untrained.mean_r2(), 0.5);

  // the same seed, the same encoder
  EncoderReport again;
  EXPECT_EQ(train_encoder(data, small_settings(), again).id(), encoder.id());
}

// one camera: a square always at the centre, of a brightness that is the label; the keypoints
// say where a filter responds, the cells' means how much
EncoderDataset brightness(std::size_t samples, std::uint64_t seed) {
  EncoderDataset d;
  d.width = d.height = 24;
  d.cameras = 1;
  d.label_names = {"brightness"};
  RandomStream rng(seed);
  const std::size_t size = 24 * 24 * 3;
  d.images.resize(samples * size);
  for (std::size_t i = 0; i < samples; ++i) {
    const double level = rng.uniform(60, 250);
    std::uint8_t* image = d.images.data() + i * size;
    for (int py = 0; py < 24; ++py) {
      for (int px = 0; px < 24; ++px) {
        const bool inside = std::abs(px - 12) <= 3 && std::abs(py - 12) <= 3;
        for (int ch = 0; ch < 3; ++ch) {
          image[(py * 24 + px) * 3 + ch] =
              static_cast<std::uint8_t>(inside ? level : rng.uniform(10, 50));
        }
      }
    }
    d.labels.push_back(level);
  }
  return d;
}

TEST(EncoderTraining, WithMapGridTheHeadReadsTheCellMeansAndTrainsTheEncoderThroughThem) {
  const EncoderDataset data = brightness(400, 4);
  EncoderTrainingSettings settings = small_settings();
  settings.map_grid = 2;
  EncoderReport report;
  const nn::ConvEncoder encoder = train_encoder(data, settings, report);
  ASSERT_EQ(report.labels.size(), 1u);
  EXPECT_GT(report.labels[0].r2, 0.9) << "rmse " << report.labels[0].rmse;
  // one camera: the head is kept, in the label's units, and a frozen encoder gives its
  // predictions on pictures it never saw
  ASSERT_TRUE(encoder.head().has_value());
  EXPECT_EQ(encoder.head()->labels, (std::vector<std::string>{"brightness"}));
  EXPECT_EQ(encoder.head()->map_grid, 2);
  const std::string file = ::testing::TempDir() + "brightness_encoder.safetensors";
  encoder.save(file);
  OwnEncoderOptions labels;
  labels.labels = true;
  const std::unique_ptr<FrozenEncoder> frozen = open_frozen_encoder(file, {}, labels);
  ASSERT_EQ(frozen->outputs(24, 24), 1u);
  const EncoderDataset fresh = brightness(100, 44);
  double sse = 0, sst = 0, mean = 0;
  for (double l : fresh.labels) mean += l / 100;
  for (std::size_t i = 0; i < 100; ++i) {
    double predicted = 0;
    frozen->encode({fresh.image(i, 0)}, 24, 24, &predicted);
    sse += (predicted - fresh.labels[i]) * (predicted - fresh.labels[i]);
    sst += (fresh.labels[i] - mean) * (fresh.labels[i] - mean);
  }
  EXPECT_GT(1 - sse / sst, 0.85) << "rmse " << std::sqrt(sse / 100);
  // the keypoints alone learn the brightness less well (the cells' gradient is checked by finite
  // differences in ConvEncoder's tests)
  EncoderTrainingSettings keypoints = small_settings();
  EncoderReport without;
  (void)train_encoder(data, keypoints, without);
  EXPECT_LT(without.labels[0].r2, report.labels[0].r2);
  // a grid finer than the last maps (12 x 12 here) is refused, naming the sizes
  settings.map_grid = 13;
  try {
    (void)train_encoder(data, settings, report);
    ADD_FAILURE() << "a 13 x 13 grid of 12 x 12 maps was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("map_grid 0 to 12 (the last layer's maps are 12x12), not 13"),
        std::string::npos)
        << e.what();
  }
}

TEST(EncoderTraining, AFocusDrawsHalfOfEveryBatchFromItsRangeAndNamesWhatIsMissing) {
  const EncoderDataset data = squares(300, 6);
  const std::size_t train = 255;
  const std::vector<std::size_t> focused = focus_frames(data, train, {"x", 3, 6});
  ASSERT_FALSE(focused.empty());
  std::size_t expected = 0;  // the frames of the first `train` with x in [3, 6], exactly
  for (std::size_t i = 0; i < train; ++i) {
    const double x = data.labels[i * 2];
    if (x >= 3 && x <= 6) {
      ASSERT_LT(expected, focused.size());
      EXPECT_EQ(focused[expected++], i);
    }
  }
  EXPECT_EQ(focused.size(), expected);
  EXPECT_TRUE(focus_frames(data, train, {}).empty());
  // a batch of 16: its first 8 from the focus, its last 8 the epoch's order as it was
  std::vector<std::size_t> order(train), batch;
  for (std::size_t i = 0; i < train; ++i) order[i] = train - 1 - i;
  RandomStream rng(2);
  for (std::size_t start : {0, 16, 48}) {
    batch_frames(order, start, 16, focused, rng, batch);
    ASSERT_EQ(batch.size(), 16u);
    for (std::size_t b = 0; b < 8; ++b) {
      const double x = data.labels[batch[b] * 2];
      EXPECT_TRUE(x >= 3 && x <= 6) << "frame " << batch[b] << " at x " << x;
    }
    for (std::size_t b = 8; b < 16; ++b) EXPECT_EQ(batch[b], order[start + b]);
  }
  batch_frames(order, 16, 16, {}, rng, batch);  // no focus: the order
  EXPECT_EQ(batch, std::vector<std::size_t>(order.begin() + 16, order.begin() + 32));

  EncoderTrainingSettings settings = small_settings();
  settings.focus = {"z", 3, 6};
  EncoderReport report;
  try {
    (void)train_encoder(data, settings, report);
    ADD_FAILURE() << "a focus on a label the frames lack was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no label 'z'"), std::string::npos) << e.what();
  }
  settings.focus = {"x", 40, 50};  // the squares are at 3 to 19
  try {
    (void)train_encoder(data, settings, report);
    ADD_FAILURE() << "an empty focus was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no training frame has x in the focus range"),
              std::string::npos)
        << e.what();
  }
}

TEST(EncoderTraining, TooFewOrInconsistentSamplesAreRefused) {
  EncoderReport report;
  EncoderDataset few = squares(12, 2);
  EXPECT_THROW((void)train_encoder(few, small_settings(), report), std::invalid_argument);
  EncoderDataset bad = squares(100, 3);
  bad.images.resize(bad.images.size() - 3);
  EXPECT_THROW((void)train_encoder(bad, small_settings(), report), std::invalid_argument);
}

}  // namespace
}  // namespace ohprl::testing

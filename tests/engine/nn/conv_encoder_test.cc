// The own image encoder: its features against the six-loop reference (encoder_reference.h), its
// gradient against finite differences through both convolutions and the spatial softmax, and
// its file: saved and loaded to the same id and features, the architecture read back, an id that
// does not match its weights refused, and an id that changes with any weight.
#include "engine/nn/conv_encoder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "engine/core/errors.h"
#include "engine/nn/grid_means.h"
#include "engine/nn/safetensors.h"
#include "tests/engine/nn/encoder_reference.h"

namespace ohprl::testing {
namespace {

namespace fs = std::filesystem;

nn::Matrix<float> normalised(const nn::ConvEncoder& e, const std::vector<std::uint8_t>& image) {
  nn::Matrix<float> x(e.inputs(), 1);
  e.normalise(image.data(), x, 0);
  return x;
}

// every 7th parameter (each block has indices on this stride) against central differences
template <class Loss>
void expect_gradient_matches_finite_differences(nn::ConvEncoder& encoder,
                                                const nn::Buffer<float>& grads, Loss loss) {
  nn::Buffer<float>& values = encoder.parameters().values();
  const double base = loss(encoder);
  int checked = 0, kinks = 0;
  for (std::size_t i = 0; i < values.size(); i += 7) {
    const float saved = values[i];
    const float h = 2e-3f;
    values[i] = saved + h;
    const double up = loss(encoder);
    values[i] = saved - h;
    const double down = loss(encoder);
    values[i] = saved;
    // a step that switches a ReLU has one-sided slopes that disagree: no derivative to compare
    if (std::abs((up - base) - (base - down)) > 1e-3 * h + 0.05 * std::abs(up - down)) {
      ++kinks;
      continue;
    }
    const double numeric = (up - down) / (2 * h);
    EXPECT_NEAR(grads[i], numeric, 1e-3 + 1e-2 * std::abs(numeric)) << "parameter " << i;
    ++checked;
  }
  EXPECT_GT(checked, 60);
  EXPECT_LT(kinks, 5);
}

TEST(ConvEncoder, FeaturesAreTheConvolutionsAndSpatialSoftmaxComputedByHand) {
  const nn::ConvEncoder encoder = small_encoder();
  ASSERT_EQ(encoder.outputs(), 8);
  for (std::uint64_t seed : {1, 2, 3}) {
    const std::vector<std::uint8_t> image = random_image(20, 16, seed);
    nn::ConvEncoderTape tape;
    encoder.forward(normalised(encoder, image), tape);
    const std::vector<double> expected = reference_features(encoder, image.data());
    ASSERT_EQ(tape.softmax.output.rows(), static_cast<Eigen::Index>(expected.size()));
    for (std::size_t k = 0; k < expected.size(); ++k) {
      EXPECT_NEAR(tape.softmax.output(static_cast<Eigen::Index>(k), 0), expected[k], 1e-5) << k;
    }
  }
}

TEST(ConvEncoder, GradientMatchesFiniteDifferencesThroughEveryLayer) {
  nn::ConvEncoder encoder = small_encoder(12, 10);
  const nn::Matrix<float> x = normalised(encoder, random_image(12, 10, 7));
  nn::Matrix<float> weights(encoder.outputs(), 1);
  RandomStream rng(11);
  for (Eigen::Index k = 0; k < weights.size(); ++k) weights(k) = float(rng.uniform(-1, 1));
  const auto loss = [&](nn::ConvEncoder& e) {
    nn::ConvEncoderTape tape;
    e.forward(x, tape);
    return static_cast<double>((tape.softmax.output.array() * weights.array()).sum());
  };
  nn::ConvEncoderTape tape;
  encoder.forward(x, tape);
  encoder.parameters().zero_grad();
  encoder.backward(tape, weights);
  const nn::Buffer<float> grads = encoder.parameters().grads();
  expect_gradient_matches_finite_differences(encoder, grads, loss);
}

TEST(ConvEncoder, GradientThroughTheMapsCellMeansMatchesFiniteDifferences) {
  // a loss of the keypoints and of the last maps' grid means, as encoder training's head with
  // map_grid reads them: backward takes the maps' share as d_maps
  nn::ConvEncoder encoder = small_encoder(12, 10);
  const nn::Matrix<float> x = normalised(encoder, random_image(12, 10, 9));
  const nn::Conv2dShape& last = encoder.layers().back().shape();
  const nn::GridMeans<float> means(last.filters, last.out_height(), last.out_width(), 2);
  RandomStream rng(13);
  nn::Matrix<float> weights(encoder.outputs(), 1);
  for (Eigen::Index k = 0; k < weights.size(); ++k) weights(k) = float(rng.uniform(-1, 1));
  std::vector<float> cell_weights(static_cast<std::size_t>(means.outputs()));
  for (float& w : cell_weights) w = float(rng.uniform(-3, 3));
  const auto loss = [&](nn::ConvEncoder& e) {
    nn::ConvEncoderTape tape;
    e.forward(x, tape);
    std::vector<double> cells(cell_weights.size());
    means.forward(tape.conv.back().output, 0, cells.data());
    double sum = (tape.softmax.output.array() * weights.array()).sum();
    for (std::size_t k = 0; k < cells.size(); ++k) sum += cell_weights[k] * cells[k];
    return sum;
  };
  nn::ConvEncoderTape tape;
  encoder.forward(x, tape);
  nn::Matrix<float> d_maps = nn::Matrix<float>::Zero(last.outputs(), 1);
  means.backward(cell_weights.data(), d_maps, 0);
  encoder.parameters().zero_grad();
  encoder.backward(tape, weights, &d_maps);
  const nn::Buffer<float> grads = encoder.parameters().grads();
  // without the maps' share the gradient differs: the cells' term is not lost
  encoder.parameters().zero_grad();
  encoder.backward(tape, weights);
  const nn::Buffer<float> keypoints_only = encoder.parameters().grads();
  double difference = 0;
  for (std::size_t i = 0; i < grads.size(); ++i) {
    difference += std::abs(grads[i] - keypoints_only[i]);
  }
  EXPECT_GT(difference, 1e-2);
  expect_gradient_matches_finite_differences(encoder, grads, loss);
  // a maps' gradient of another shape is refused
  const nn::Matrix<float> wrong = nn::Matrix<float>::Zero(last.outputs() + 1, 1);
  EXPECT_THROW(encoder.backward(tape, weights, &wrong), std::invalid_argument);
}

TEST(ConvEncoder, FileRoundTripsAndItsIdNamesTheWeights) {
  const std::string path =
      (fs::temp_directory_path() / ("ohprl-encoder-" + std::to_string(::getpid()) + ".safetensors"))
          .string();
  nn::ConvEncoder encoder = small_encoder();
  encoder.save(path);
  const nn::ConvEncoder loaded = nn::ConvEncoder::load(path);
  EXPECT_EQ(loaded.id(), encoder.id());
  EXPECT_EQ(loaded.spec().architecture(), "3x20x16 6k5s2p2r 4k3s1p1 t0.7");
  EXPECT_EQ(loaded.spec().mean, encoder.spec().mean);
  EXPECT_EQ(loaded.spec().deviation, encoder.spec().deviation);
  const std::vector<std::uint8_t> image = random_image(20, 16, 5);
  nn::ConvEncoderTape a, b;
  encoder.forward(normalised(encoder, image), a);
  loaded.forward(normalised(loaded, image), b);
  EXPECT_EQ(a.softmax.output, b.softmax.output);
  // PyTorch's layout: [filters, channels, k, k]
  const nn::SafetensorsFile file(path);
  EXPECT_EQ(file.record("conv0.weight").shape, (std::vector<std::int64_t>{6, 3, 5, 5}));
  EXPECT_FLOAT_EQ(file.f32("conv0.weight", 0)[1 * 75 + 2 * 25 + 3 * 5 + 4],
                  encoder.parameters().value(0)(1, (2 * 5 + 3) * 5 + 4));

  // one weight changed: another id
  const std::string before = encoder.id();
  encoder.parameters().values()[17] += 1e-3f;
  EXPECT_NE(encoder.id(), before);
  EXPECT_EQ(encoder.id().rfind("small@", 0), 0u);

  // a file whose recorded id is not its weights' is refused, naming both
  std::vector<nn::TensorRecord> tensors;
  for (const std::string& name : file.names()) tensors.push_back(file.record(name));
  std::map<std::string, std::string> meta = file.metadata();
  meta["id"] = "small@00000000";
  nn::write_safetensors(path, tensors, meta);
  try {
    (void)nn::ConvEncoder::load(path);
    ADD_FAILURE() << "loaded";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("small@00000000"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(before), std::string::npos) << e.what();
  }
  meta["architecture"] = "3x20x16 6k5s2q2r";
  nn::write_safetensors(path, tensors, meta);
  EXPECT_THROW((void)nn::ConvEncoder::load(path), RuntimeError);
  fs::remove(path);
}

// a head of two labels on the small encoder's 8 keypoints and 4 x 2 x 2 cells
nn::EncoderLabelHead random_head(std::uint64_t seed) {
  nn::EncoderLabelHead head;
  head.labels = {"travel", "depth"};
  head.map_grid = 2;
  head.weight.resize(2, 8 + 16);
  head.bias.resize(2, 1);
  RandomStream rng(seed);
  for (Eigen::Index k = 0; k < head.weight.size(); ++k) head.weight.data()[k] = rng.uniform(-1, 1);
  head.bias << 0.25f, -3.0f;
  return head;
}

TEST(ConvEncoder, ALabelHeadIsSavedWithItsEncoderAndNamedInItsId) {
  const std::string path = (fs::temp_directory_path() /
                            ("ohprl-encoder-head-" + std::to_string(::getpid()) + ".safetensors"))
                               .string();
  nn::ConvEncoder encoder = small_encoder();
  const std::string headless = encoder.id();
  encoder.set_head(random_head(3));
  EXPECT_NE(encoder.id(), headless);
  encoder.save(path);
  const nn::ConvEncoder loaded = nn::ConvEncoder::load(path);
  ASSERT_TRUE(loaded.head().has_value());
  EXPECT_EQ(loaded.id(), encoder.id());
  EXPECT_EQ(loaded.head()->labels, (std::vector<std::string>{"travel", "depth"}));
  EXPECT_EQ(loaded.head()->map_grid, 2);
  EXPECT_EQ(loaded.head()->weight, encoder.head()->weight);
  EXPECT_EQ(loaded.head()->bias, encoder.head()->bias);
  const nn::SafetensorsFile file(path);  // PyTorch's Linear layout: [labels, features]
  EXPECT_EQ(file.record("head.weight").shape, (std::vector<std::int64_t>{2, 24}));
  EXPECT_FLOAT_EQ(file.f32("head.weight", 48)[24 + 5], encoder.head()->weight(1, 5));
  // another weight of the head, another id
  nn::EncoderLabelHead other = random_head(3);
  other.weight(1, 7) += 1e-3f;
  nn::ConvEncoder changed = small_encoder();
  changed.set_head(other);
  EXPECT_NE(changed.id(), encoder.id());
  // a head that does not fit the features is refused, naming the sizes
  nn::EncoderLabelHead narrow = random_head(3);
  narrow.weight.conservativeResize(2, 23);
  try {
    changed.set_head(narrow);
    ADD_FAILURE() << "a 2x23 head of 24 features was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2x24 weight"), std::string::npos) << e.what();
  }
  // a label's name with a comma would not read back
  nn::EncoderLabelHead comma = random_head(3);
  comma.labels[0] = "a,b";
  EXPECT_THROW(changed.set_head(comma), std::invalid_argument);
  // a head's weight stored transposed is refused, though its count is right
  {
    std::vector<nn::TensorRecord> tensors;
    for (const std::string& name : file.names()) {
      nn::TensorRecord t = file.record(name);
      if (name == "head.weight") t = nn::tensor(name, std::vector<float>(48, 0.0f), {24, 2});
      tensors.push_back(t);
    }
    const std::string transposed = path + ".t.safetensors";
    nn::write_safetensors(transposed, tensors, file.metadata());
    try {
      (void)nn::ConvEncoder::load(transposed);
      ADD_FAILURE() << "a [24, 2] head was loaded";
    } catch (const RuntimeError& e) {
      EXPECT_NE(std::string(e.what()).find("head.weight is not [2, 24]"), std::string::npos)
          << e.what();
    }
    fs::remove(transposed);
  }
  // a file whose head tensor is short is refused on loading
  std::vector<nn::TensorRecord> tensors;
  for (const std::string& name : file.names()) {
    nn::TensorRecord t = file.record(name);
    if (name == "head.weight") {
      t = nn::tensor(name, std::vector<float>(40, 0.0f), {2, 20});
    }
    tensors.push_back(t);
  }
  nn::write_safetensors(path, tensors, file.metadata());
  EXPECT_THROW((void)nn::ConvEncoder::load(path), RuntimeError);
  fs::remove(path);
}

}  // namespace
}  // namespace ohprl::testing

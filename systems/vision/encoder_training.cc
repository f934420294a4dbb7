#include "systems/vision/encoder_training.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "engine/core/random.h"
#include "engine/nn/adam.h"
#include "engine/nn/gemm.h"
#include "engine/nn/grid_means.h"

namespace ohprl {

namespace {

struct Standardised {
  std::vector<double> mean, deviation;
};

Standardised label_statistics(const EncoderDataset& d, std::size_t samples) {
  const std::size_t n = d.label_names.size();
  Standardised s{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  for (std::size_t i = 0; i < samples; ++i) {
    for (std::size_t k = 0; k < n; ++k) s.mean[k] += d.labels[i * n + k] / samples;
  }
  for (std::size_t i = 0; i < samples; ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      const double e = d.labels[i * n + k] - s.mean[k];
      s.deviation[k] += e * e / samples;
    }
  }
  for (double& v : s.deviation) v = std::sqrt(v);
  return s;
}

// the training images' mean and deviation per channel, in [0, 1]
void image_statistics(const EncoderDataset& d, std::size_t samples, nn::ConvEncoderSpec& spec) {
  double sum[3] = {0, 0, 0}, squares[3] = {0, 0, 0};
  std::size_t count = 0;
  const std::size_t pixels = static_cast<std::size_t>(d.width) * d.height;
  for (std::size_t i = 0; i < samples; i += std::max<std::size_t>(1, samples / 500)) {
    for (int c = 0; c < d.cameras; ++c) {
      const std::uint8_t* p = d.image(i, c);
      for (std::size_t k = 0; k < pixels; ++k) {
        for (int ch = 0; ch < 3; ++ch) {
          const double v = p[k * 3 + ch] / 255.0;
          sum[ch] += v;
          squares[ch] += v * v;
        }
      }
      count += pixels;
    }
  }
  for (int ch = 0; ch < 3; ++ch) {
    const double mean = sum[ch] / count;
    spec.mean[ch] = static_cast<float>(mean);
    spec.deviation[ch] =
        static_cast<float>(std::max(std::sqrt(squares[ch] / count - mean * mean), 1e-3));
  }
}

// the image shifted by (dx, dy) pixels with its edges replicated, as DrQ's and HIL-SERL's
// random crop of a padded image
void shifted(const std::uint8_t* rgb, int width, int height, int pad, int dx, int dy,
             std::vector<std::uint8_t>& out) {
  const cv::Mat image(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb));
  cv::Mat padded;
  cv::copyMakeBorder(image, padded, pad, pad, pad, pad, cv::BORDER_REPLICATE);
  out.resize(static_cast<std::size_t>(width) * height * 3);
  cv::Mat target(height, width, CV_8UC3, out.data());
  padded(cv::Rect(pad + dx, pad + dy, width, height)).copyTo(target);
}

}  // namespace

std::vector<std::size_t> focus_frames(const EncoderDataset& data, std::size_t train,
                                      const EncoderTrainingSettings::Focus& focus) {
  std::vector<std::size_t> focused;
  if (focus.label.empty()) return focused;
  const auto it = std::find(data.label_names.begin(), data.label_names.end(), focus.label);
  if (it == data.label_names.end()) {
    throw std::invalid_argument("encoder training: no label '" + focus.label + "' to focus on");
  }
  const auto k = static_cast<std::size_t>(it - data.label_names.begin());
  const std::size_t labels = data.label_names.size();
  for (std::size_t i = 0; i < train; ++i) {
    const double v = data.labels[i * labels + k];
    if (v >= focus.from && v <= focus.to) focused.push_back(i);
  }
  if (focused.empty()) {
    throw std::invalid_argument("encoder training: no training frame has " + focus.label +
                                " in the focus range");
  }
  return focused;
}

void batch_frames(const std::vector<std::size_t>& order, std::size_t start, std::size_t batch,
                  const std::vector<std::size_t>& focused, RandomStream& rng,
                  std::vector<std::size_t>& out) {
  out.assign(order.begin() + static_cast<std::ptrdiff_t>(start),
             order.begin() + static_cast<std::ptrdiff_t>(start + batch));
  for (std::size_t b = 0; !focused.empty() && b < batch / 2; ++b) {
    out[b] = focused[static_cast<std::size_t>(rng.uniform() * focused.size()) % focused.size()];
  }
}

double EncoderReport::mean_r2() const {
  double sum = 0;
  int counted = 0;
  for (const Label& l : labels) {
    if (l.constant) continue;
    sum += l.r2;
    ++counted;
  }
  return counted > 0 ? sum / counted : 0.0;
}

nn::ConvEncoder train_encoder(const EncoderDataset& data, const EncoderTrainingSettings& settings,
                              EncoderReport& report,
                              const std::function<void(int, double)>& progress) {
  const std::size_t n = data.samples(), labels = data.label_names.size();
  if (labels == 0) throw std::invalid_argument("encoder training: no labels to learn");
  if (data.cameras < 1 || data.images.size() != n * data.cameras * data.width * data.height * 3) {
    throw std::invalid_argument("encoder training: images do not match the samples and cameras");
  }
  const auto holdout = static_cast<std::size_t>(std::round(settings.holdout * n));
  const std::size_t train = n - holdout;
  if (train < static_cast<std::size_t>(settings.batch) || holdout < 2) {
    throw std::invalid_argument("encoder training: " + std::to_string(n) +
                                " samples are too few (a batch of " +
                                std::to_string(settings.batch) + " and a held-out share)");
  }
  nn::ConvEncoderSpec spec;
  spec.name = settings.name;
  spec.width = data.width;
  spec.height = data.height;
  spec.layers = settings.layers;
  spec.temperature = settings.temperature;
  image_statistics(data, train, spec);
  nn::ConvEncoder encoder(spec);
  RandomStream rng(settings.seed);
  encoder.initialize(rng);

  const Eigen::Index cams = data.cameras, keypoints = encoder.outputs();
  const nn::Conv2dShape& last = encoder.layers().back().shape();
  const Eigen::Index widest = std::min(last.out_height(), last.out_width());
  if (settings.map_grid < 0 || settings.map_grid > widest) {
    throw std::invalid_argument("encoder training: map_grid 0 to " + std::to_string(widest) +
                                " (the last layer's maps are " + std::to_string(last.out_height()) +
                                "x" + std::to_string(last.out_width()) + "), not " +
                                std::to_string(settings.map_grid));
  }
  std::optional<nn::GridMeans<float>> means;
  if (settings.map_grid > 0) {
    means.emplace(last.filters, last.out_height(), last.out_width(), settings.map_grid);
  }
  const Eigen::Index per_image = keypoints + (means ? means->outputs() : 0);
  const Eigen::Index features = per_image * cams, outputs = static_cast<Eigen::Index>(labels);
  nn::Parameters<float> head;
  const std::size_t w_block = head.add("head.weight", outputs, features);
  const std::size_t b_block = head.add("head.bias", outputs, 1);
  {
    const double limit = std::sqrt(3.0 / static_cast<double>(features));
    nn::MatrixMap<float> w = head.value(w_block);
    for (Eigen::Index k = 0; k < w.size(); ++k) w.data()[k] = float(rng.uniform(-limit, limit));
  }
  const nn::Adam<float>::Settings adam{settings.learning_rate};
  nn::Adam<float> encoder_adam(encoder.parameters().size(), adam), head_adam(head.size(), adam);
  const Standardised target = label_statistics(data, train);
  // a label that hardly varies (a bell's height on the table: 0.1 mm) has nothing to teach, and
  // standardising it would amplify its noise
  constexpr double kConstant = 1e-4;
  std::vector<bool> constant(labels);
  for (std::size_t k = 0; k < labels; ++k) constant[k] = target.deviation[k] < kConstant;
  if (std::all_of(constant.begin(), constant.end(), [](bool c) { return c; })) {
    throw std::invalid_argument("encoder training: every label is constant over the frames");
  }

  std::vector<std::size_t> order(train), picked;
  std::iota(order.begin(), order.end(), 0);
  const std::vector<std::size_t> focused = focus_frames(data, train, settings.focus);
  nn::Matrix<float> x, y, d_pred, d_features, d_maps, image_features, d_image_features;
  std::vector<std::uint8_t> moved;
  nn::ConvEncoderTape tape;
  const int pad = settings.random_shift;
  // the head's prediction for the batch's features: each image's keypoints, then its cells'
  // means (per_image x cams*batch, seen as features x batch: a sample's cameras are adjacent
  // columns)
  const auto predict = [&](Eigen::Index batch) {
    image_features.resize(per_image, batch * cams);
    image_features.topRows(keypoints) = tape.softmax.output;
    if (means) {
      for (Eigen::Index j = 0; j < batch * cams; ++j) {
        means->forward(tape.conv.back().output, j, image_features.col(j).data() + keypoints);
      }
    }
    const Eigen::Map<const nn::Matrix<float>> f(image_features.data(), features, batch);
    y.resize(outputs, batch);
    nn::gemm<float>(nn::Op::none, nn::Op::none, 1.0f, head.value(w_block), f, 0.0f, y);
    y.colwise() += head.value(b_block).col(0);
  };
  for (int epoch = 0; epoch < settings.epochs; ++epoch) {
    for (std::size_t i = order.size(); i > 1; --i) {
      std::swap(order[i - 1], order[static_cast<std::size_t>(rng.uniform() * i) % i]);
    }
    double loss_sum = 0;
    std::size_t batches = 0;
    for (std::size_t start = 0; start + settings.batch <= train; start += settings.batch) {
      const Eigen::Index batch = settings.batch;
      batch_frames(order, start, static_cast<std::size_t>(batch), focused, rng, picked);
      x.resize(encoder.inputs(), batch * cams);
      for (Eigen::Index b = 0; b < batch; ++b) {
        for (Eigen::Index c = 0; c < cams; ++c) {
          const std::uint8_t* image = data.image(picked[b], static_cast<int>(c));
          if (pad > 0) {
            const int dx = static_cast<int>(rng.uniform() * (2 * pad + 1)) - pad;
            const int dy = static_cast<int>(rng.uniform() * (2 * pad + 1)) - pad;
            shifted(image, data.width, data.height, pad, std::clamp(dx, -pad, pad),
                    std::clamp(dy, -pad, pad), moved);
            image = moved.data();
          }
          encoder.normalise(image, x, b * cams + c);
        }
      }
      encoder.forward(x, tape);
      predict(batch);
      d_pred.resize(outputs, batch);
      double loss = 0;
      for (Eigen::Index b = 0; b < batch; ++b) {
        const double* l = data.labels.data() + picked[b] * labels;
        for (Eigen::Index k = 0; k < outputs; ++k) {
          const double e =
              constant[k] ? 0.0 : y(k, b) - (l[k] - target.mean[k]) / target.deviation[k];
          loss += e * e;
          d_pred(k, b) = static_cast<float>(2 * e / (batch * outputs));
        }
      }
      loss_sum +=
          loss / (batch * static_cast<double>(std::count(constant.begin(), constant.end(), false)));
      ++batches;
      head.zero_grad();
      encoder.parameters().zero_grad();
      const Eigen::Map<const nn::Matrix<float>> f(image_features.data(), features, batch);
      nn::gemm<float>(nn::Op::none, nn::Op::transpose, 1.0f, d_pred, f, 0.0f, head.grad(w_block));
      head.grad(b_block).col(0) = d_pred.rowwise().sum();
      d_image_features.resize(per_image, batch * cams);
      Eigen::Map<nn::Matrix<float>> df(d_image_features.data(), features, batch);
      nn::gemm<float>(nn::Op::transpose, nn::Op::none, 1.0f, head.value(w_block), d_pred, 0.0f, df);
      d_features = d_image_features.topRows(keypoints);
      if (means) {
        d_maps.setZero(last.outputs(), batch * cams);
        for (Eigen::Index j = 0; j < batch * cams; ++j) {
          means->backward(d_image_features.col(j).data() + keypoints, d_maps, j);
        }
      }
      encoder.backward(tape, d_features, means ? &d_maps : nullptr);
      encoder_adam.step(encoder.parameters());
      head_adam.step(head);
    }
    report.epoch_loss.push_back(loss_sum / std::max<std::size_t>(1, batches));
    if (progress) progress(epoch + 1, report.epoch_loss.back());
  }

  // held out: the encoder and head as trained, no augmentation
  std::vector<double> sse(labels, 0.0), sst(labels, 0.0), mean(labels, 0.0);
  for (std::size_t i = train; i < n; ++i) {
    for (std::size_t k = 0; k < labels; ++k) mean[k] += data.labels[i * labels + k] / holdout;
  }
  for (std::size_t start = train; start < n; start += settings.batch) {
    const auto batch = static_cast<Eigen::Index>(std::min<std::size_t>(settings.batch, n - start));
    x.resize(encoder.inputs(), batch * cams);
    for (Eigen::Index b = 0; b < batch; ++b) {
      for (Eigen::Index c = 0; c < cams; ++c) {
        encoder.normalise(data.image(start + b, static_cast<int>(c)), x, b * cams + c);
      }
    }
    encoder.forward(x, tape);
    predict(batch);
    for (Eigen::Index b = 0; b < batch; ++b) {
      const double* l = data.labels.data() + (start + b) * labels;
      for (std::size_t k = 0; k < labels; ++k) {
        const double predicted =
            constant[k] ? target.mean[k]
                        : y(static_cast<Eigen::Index>(k), b) * target.deviation[k] + target.mean[k];
        sse[k] += (predicted - l[k]) * (predicted - l[k]);
        sst[k] += (l[k] - mean[k]) * (l[k] - mean[k]);
      }
    }
  }
  report.labels.clear();
  for (std::size_t k = 0; k < labels; ++k) {
    report.labels.push_back({data.label_names[k], sst[k] > 0 ? 1.0 - sse[k] / sst[k] : 0.0,
                             std::sqrt(sse[k] / holdout), bool(constant[k])});
  }
  report.training_samples = train;
  report.holdout_samples = holdout;
  if (cams == 1) {  // a head of one image's features: kept, in the labels' own units
    nn::EncoderLabelHead kept;
    kept.labels = data.label_names;
    kept.map_grid = settings.map_grid;
    kept.weight = head.value(w_block);
    kept.bias = head.value(b_block);
    for (Eigen::Index k = 0; k < outputs; ++k) {
      const auto label = static_cast<std::size_t>(k);
      const double scale = constant[label] ? 0.0 : target.deviation[label];
      kept.weight.row(k) *= static_cast<float>(scale);
      kept.bias(k, 0) = static_cast<float>(kept.bias(k, 0) * scale + target.mean[label]);
    }
    encoder.set_head(std::move(kept));
  }
  return encoder;
}

}  // namespace ohprl

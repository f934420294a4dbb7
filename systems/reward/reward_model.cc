#include "systems/reward/reward_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/core/errors.h"
#include "engine/nn/safetensors.h"
#include "engine/pipeline/scalar_format.h"

namespace ohprl {
namespace {

nn::MlpShape shape_for(std::size_t inputs, const std::vector<Eigen::Index>& hidden) {
  nn::MlpShape shape;
  shape.inputs = static_cast<Eigen::Index>(inputs);
  shape.hidden = hidden;
  shape.outputs = 1;
  return shape;
}

std::size_t total_size(const std::vector<RewardFeatureLayout::Feature>& features) {
  std::size_t n = 0;
  for (const auto& f : features) n += f.size;
  return n;
}

// FNV-1a over every tensor's name and bytes and every metadata entry but the checksum itself
std::string checksum(const std::vector<nn::TensorRecord>& tensors,
                     const std::map<std::string, std::string>& metadata) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&h](const std::string& text) {
    for (char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    h = (h ^ 0xffu) * 1099511628211ull;  // a separator, so "ab"+"c" differs from "a"+"bc"
  };
  for (const nn::TensorRecord& t : tensors) {
    add(t.name);
    for (unsigned char b : t.bytes) h = (h ^ b) * 1099511628211ull;
  }
  for (const auto& [key, value] : metadata) {  // std::map: sorted, so the order is fixed
    if (key == "checksum") continue;
    add(key);
    add(value);
  }
  return std::to_string(h);
}

bool all_finite(const std::vector<float>& v) {
  return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

// as checkpoints store them: a column vector as a vector, a matrix as [inputs, outputs]
std::vector<std::int64_t> block_shape(const nn::ParameterBlock& b) {
  return b.cols == 1 ? std::vector<std::int64_t>{b.rows}
                     : std::vector<std::int64_t>{b.cols, b.rows};
}

std::vector<nn::TensorRecord> model_tensors(const RewardModel& m) {
  std::vector<nn::TensorRecord> out;
  const auto n = static_cast<std::int64_t>(m.input_size());
  out.push_back(nn::tensor("input.mean", m.mean, {n}));
  out.push_back(nn::tensor("input.inv_std", m.inv_std, {n}));
  const nn::Parameters<float>& p = m.parameters();
  for (const nn::ParameterBlock& b : p.blocks()) {
    const float* begin = p.values().data() + b.offset;
    out.push_back(nn::tensor(b.name, std::vector<float>(begin, begin + b.size()), block_shape(b)));
  }
  return out;
}

std::string join_sizes(const std::vector<Eigen::Index>& sizes) {
  std::string out;
  for (Eigen::Index s : sizes) out += (out.empty() ? "" : ",") + std::to_string(s);
  return out;
}

}  // namespace

RewardModel::RewardModel(std::string source, std::vector<Feature> features,
                         std::vector<Eigen::Index> hidden)
    : source_(std::move(source)),
      features_(std::move(features)),
      input_size_(total_size(features_)),
      hidden_(std::move(hidden)),
      net_(params_, "classifier", shape_for(input_size_, hidden_)) {
  mean.assign(input_size_, 0.0f);
  inv_std.assign(input_size_, 1.0f);
}

RewardModel::RewardModel(const RewardModel& other)
    : RewardModel(other.source_, other.features_, other.hidden_) {
  mean = other.mean;
  inv_std = other.inv_std;
  threshold = other.threshold;
  params_.copy_values_from(other.params_);
}

void RewardModel::standardize(const double* rows, std::size_t count, nn::Matrix<float>& out) const {
  out.resize(static_cast<Eigen::Index>(input_size_), static_cast<Eigen::Index>(count));
  for (std::size_t c = 0; c < count; ++c) {
    const double* row = rows + c * input_size_;
    for (std::size_t k = 0; k < input_size_; ++k) {
      out(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) =
          (static_cast<float>(row[k]) - mean[k]) * inv_std[k];
    }
  }
}

void RewardModel::logits(const nn::Matrix<float>& x, nn::MlpTape<float>& tape) const {
  net_.forward(params_, x, tape);
}

double RewardModel::probability(const double* row, nn::MlpTape<float>& tape,
                                nn::Matrix<float>& scratch) const {
  standardize(row, 1, scratch);
  logits(scratch, tape);
  return sigmoid(static_cast<double>(tape.output(0, 0)));
}

std::string describe_features(const std::vector<RewardFeatureLayout::Feature>& features) {
  std::string out;
  for (const auto& f : features)
    out += (out.empty() ? "" : ",") + f.name + ":" + std::to_string(f.size);
  return out;
}

std::vector<RewardFeatureLayout::Feature> parse_features(const std::string& text) {
  std::vector<RewardFeatureLayout::Feature> out;
  std::stringstream list(text);
  std::string item;
  std::size_t offset = 0;
  while (std::getline(list, item, ',')) {
    const auto colon = item.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == item.size()) {
      throw std::invalid_argument("feature list item '" + item + "' is not name:size");
    }
    const auto size = parse_int64(item.substr(colon + 1));
    if (!size || *size < 1 || *size > kMaxFeatureSize) {
      throw std::invalid_argument("feature list item '" + item + "' has a bad size (1 to " +
                                  std::to_string(kMaxFeatureSize) + ")");
    }
    out.push_back({item.substr(0, colon), offset, static_cast<std::size_t>(*size)});
    offset += static_cast<std::size_t>(*size);
  }
  if (out.empty()) throw std::invalid_argument("empty feature list");
  return out;
}

void save_reward_model(const std::string& path, const RewardModel& model,
                       const std::map<std::string, std::string>& notes) {
  const std::vector<nn::TensorRecord> tensors = model_tensors(model);
  std::map<std::string, std::string> meta = notes;
  meta["format"] = kRewardModelFormat;
  meta["version"] = std::to_string(kRewardModelVersion);
  meta["source"] = model.source();
  meta["features"] = describe_features(model.features());
  meta["hidden"] = join_sizes(model.hidden());
  meta["threshold"] = format_double(model.threshold);
  const nn::Buffer<float>& values = model.parameters().values();
  if (!all_finite(model.mean) || !all_finite(model.inv_std) ||
      !std::all_of(values.begin(), values.end(), [](float x) { return std::isfinite(x); })) {
    throw RuntimeError(path + ": not written: the model has non-finite weights");
  }
  meta["checksum"] = checksum(tensors, meta);
  nn::write_safetensors(path, tensors, meta);
}

RewardModel load_reward_model(const std::string& path) {
  const nn::SafetensorsFile file(path);
  const nn::FileKind kind{kRewardModelFormat, kRewardModelVersion, "a reward classifier"};
  kind.check(file);
  auto meta = [&](const std::string& key) { return kind.metadata(file, key); };
  // the whole file is checked before anything is built from its sizes
  std::vector<nn::TensorRecord> stored;
  for (const std::string& name : file.names()) stored.push_back(file.record(name));
  if (checksum(stored, file.metadata()) != meta("checksum")) {
    throw RuntimeError(path + ": checksum mismatch: the file is damaged or was edited");
  }
  std::vector<RewardFeatureLayout::Feature> features;
  std::vector<Eigen::Index> hidden;
  double threshold = 0.0;
  try {
    features = parse_features(meta("features"));
    std::stringstream list(meta("hidden"));
    std::string item;
    while (std::getline(list, item, ',')) {
      const auto size = parse_int64(item);
      if (!size || *size < 1 || *size > kMaxHiddenSize) {
        throw std::invalid_argument("hidden size '" + item + "'");
      }
      hidden.push_back(static_cast<Eigen::Index>(*size));
    }
    const auto parsed = parse_double(meta("threshold"));
    if (!parsed) throw std::invalid_argument("threshold '" + meta("threshold") + "'");
    threshold = *parsed;
  } catch (const std::invalid_argument& e) {
    throw RuntimeError(path + ": malformed metadata (" + e.what() + ")");
  }
  if (!(threshold > 0.0 && threshold < 1.0)) {
    throw RuntimeError(path + ": threshold " + meta("threshold") + " is not in (0, 1)");
  }
  const std::size_t inputs = total_size(features);
  if (!file.has("input.mean") || file.record("input.mean").shape !=
                                     std::vector<std::int64_t>{static_cast<std::int64_t>(inputs)}) {
    throw RuntimeError(path + ": its feature list (" + std::to_string(inputs) +
                       " values) does not match its input.mean tensor");
  }
  // the network its sizes describe must be the one stored (so a damaged size cannot allocate
  // more than the file holds)
  std::size_t described = 0, in = inputs;
  for (Eigen::Index h : hidden) {
    described += (in + 3) * static_cast<std::size_t>(h);  // weight, bias, LayerNorm scale, shift
    in = static_cast<std::size_t>(h);
  }
  described += in + 1;
  std::size_t stored_values = 0;
  for (const nn::TensorRecord& t : stored) {
    if (t.name.rfind("classifier.", 0) == 0) stored_values += t.bytes.size() / sizeof(float);
  }
  if (described != stored_values) {
    throw RuntimeError(path + ": its sizes describe a network of " + std::to_string(described) +
                       " parameters, the file holds " + std::to_string(stored_values));
  }
  RewardModel model(meta("source"), features, hidden);
  model.threshold = threshold;
  model.mean = file.f32("input.mean", model.input_size());
  model.inv_std = file.f32("input.inv_std", model.input_size());
  nn::Parameters<float>& p = model.parameters();
  for (const nn::ParameterBlock& b : p.blocks()) {
    if (!file.has(b.name)) throw RuntimeError(path + ": no tensor '" + b.name + "'");
    if (file.record(b.name).shape != block_shape(b)) {
      throw RuntimeError(path + ": tensor '" + b.name + "' has another shape than its " +
                         "metadata's sizes say");
    }
    const std::vector<float> values = file.f32(b.name, b.size());
    std::copy(values.begin(), values.end(),
              p.values().begin() + static_cast<std::ptrdiff_t>(b.offset));
  }
  if (!all_finite(model.mean) || !all_finite(model.inv_std) ||
      !std::all_of(p.values().begin(), p.values().end(),
                   [](float x) { return std::isfinite(x); })) {
    throw RuntimeError(path + ": non-finite weights");
  }
  return model;
}

}  // namespace ohprl

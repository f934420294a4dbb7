#include "engine/nn/conv_encoder.h"

#include <charconv>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "engine/core/crc32c.h"
#include "engine/core/errors.h"
#include "engine/nn/safetensors.h"

namespace ohprl::nn {

namespace {

const FileKind kEncoderFile{"ohprl-encoder", 1, "an ohprl image encoder"};

// each layer's input shape, the first the image's
std::vector<Conv2dShape> layer_shapes(const ConvEncoderSpec& spec) {
  if (spec.layers.empty()) throw std::invalid_argument("an encoder needs at least one layer");
  if (spec.channels != 3) throw std::invalid_argument("an encoder takes 3-channel (RGB) images");
  std::vector<Conv2dShape> shapes;
  Eigen::Index channels = spec.channels, height = spec.height, width = spec.width;
  for (const ConvLayerSpec& l : spec.layers) {
    Conv2dShape s{channels, height, width, l.filters, l.kernel, l.stride, l.padding, l.relu};
    shapes.push_back(s);
    channels = l.filters;
    height = s.out_height();
    width = s.out_width();
  }
  return shapes;
}

SpatialSoftmax<float> softmax_after(const ConvEncoderSpec& spec) {
  const Conv2dShape last = layer_shapes(spec).back();
  return {last.filters, last.out_height(), last.out_width(), spec.temperature};
}

// the shortest text that reads back as the same float ("0.7", not "0.699999988")
std::string shortest(float v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof(text), v).ptr;
  return std::string(text, end);
}

std::string numbers(const std::array<float, 3>& v) {
  return shortest(v[0]) + "," + shortest(v[1]) + "," + shortest(v[2]);
}

std::array<float, 3> parse_numbers(const std::string& path, const std::string& key,
                                   const std::string& text) {
  std::array<float, 3> v{};
  char tail = 0;
  if (std::sscanf(text.c_str(), "%f,%f,%f%c", &v[0], &v[1], &v[2], &tail) != 3) {
    throw RuntimeError(path + ": encoder metadata '" + key + "' is not three numbers: '" + text +
                       "'");
  }
  return v;
}

// "3x64x64 16k5s2p2r 32k3s1p1 t1" back into a spec
ConvEncoderSpec parse_architecture(const std::string& path, const std::string& text) {
  ConvEncoderSpec spec;
  spec.layers.clear();
  std::istringstream in(text);
  std::string word;
  long long c = 0, h = 0, w = 0;
  char tail = 0;
  if (!(in >> word) || std::sscanf(word.c_str(), "%lldx%lldx%lld%c", &c, &h, &w, &tail) != 3) {
    throw RuntimeError(path + ": encoder architecture '" + text + "' does not start CxHxW");
  }
  spec.channels = c;
  spec.height = h;
  spec.width = w;
  while (in >> word) {
    float t = 0;
    if (std::sscanf(word.c_str(), "t%f%c", &t, &tail) == 1) {
      spec.temperature = t;
      continue;
    }
    long long f = 0, k = 0, s = 0, p = 0;
    char relu = 0;
    const int n =
        std::sscanf(word.c_str(), "%lldk%llds%lldp%lld%c%c", &f, &k, &s, &p, &relu, &tail);
    if (n < 4 || n > 5 || (n == 5 && relu != 'r')) {
      throw RuntimeError(path + ": encoder layer '" + word + "' is not FkKsSpP[r]");
    }
    spec.layers.push_back({f, k, s, p, n == 5});
  }
  return spec;
}

// "g4 travel,other": the head's grid and its labels, as the file's metadata records them
std::string head_labels_text(const EncoderLabelHead& head) {
  std::string text = "g" + std::to_string(head.map_grid) + " ";
  for (std::size_t i = 0; i < head.labels.size(); ++i) text += (i ? "," : "") + head.labels[i];
  return text;
}

EncoderLabelHead parse_head(const std::string& path, const std::string& text) {
  EncoderLabelHead head;
  long long grid = -1;
  const auto space = text.find(' ');
  if (text.size() < 3 || text[0] != 'g' || space == std::string::npos ||
      std::sscanf(text.c_str(), "g%lld", &grid) != 1 || grid < 0) {
    throw RuntimeError(path + ": encoder metadata 'head' is not 'gG LABEL,...': '" + text + "'");
  }
  head.map_grid = grid;
  std::istringstream names(text.substr(space + 1));
  for (std::string label; std::getline(names, label, ',');) {
    if (label.empty()) throw RuntimeError(path + ": encoder metadata 'head' has an empty label");
    head.labels.push_back(label);
  }
  return head;
}

}  // namespace

std::string ConvEncoderSpec::architecture() const {
  std::ostringstream out;
  out << channels << "x" << height << "x" << width;
  for (const ConvLayerSpec& l : layers) {
    out << " " << l.filters << "k" << l.kernel << "s" << l.stride << "p" << l.padding
        << (l.relu ? "r" : "");
  }
  out << " t" << shortest(temperature);
  return out.str();
}

ConvEncoder::ConvEncoder(ConvEncoderSpec spec)
    : spec_(std::move(spec)), softmax_(softmax_after(spec_)) {
  const std::vector<Conv2dShape> shapes = layer_shapes(spec_);
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    convs_.emplace_back(params_, "conv" + std::to_string(i), shapes[i]);
  }
}

void ConvEncoder::set_head(EncoderLabelHead head) {
  const Conv2dShape last = layer_shapes(spec_).back();
  if (head.map_grid < 0 || head.map_grid > std::min(last.out_height(), last.out_width())) {
    throw std::invalid_argument("encoder head: a map grid of 0 to " +
                                std::to_string(std::min(last.out_height(), last.out_width())) +
                                ", not " + std::to_string(head.map_grid));
  }
  const Eigen::Index features = outputs() + last.filters * head.map_grid * head.map_grid;
  const auto labels = static_cast<Eigen::Index>(head.labels.size());
  for (const std::string& l : head.labels) {
    if (l.empty() || l.find(',') != std::string::npos) {
      throw std::invalid_argument(
          "encoder head: a label's name may be neither empty nor hold a "
          "comma: '" +
          l + "'");
    }
  }
  if (labels == 0 || head.weight.rows() != labels || head.weight.cols() != features ||
      head.bias.rows() != labels || head.bias.cols() != 1) {
    throw std::invalid_argument(
        "encoder head: " + std::to_string(labels) + " labels need a " + std::to_string(labels) +
        "x" + std::to_string(features) + " weight and " + std::to_string(labels) + " biases, not " +
        std::to_string(head.weight.rows()) + "x" + std::to_string(head.weight.cols()) + " and " +
        std::to_string(head.bias.size()));
  }
  head_ = std::move(head);
}

void ConvEncoder::initialize(RandomStream& rng) {
  for (const Conv2d<float>& c : convs_) c.initialize(params_, rng);
}

std::vector<float> ConvEncoder::torch_weights(std::size_t layer) const {
  const ConstMatrixMap<float> w = params_.value(2 * layer);  // filters x taps, column-major
  std::vector<float> out(static_cast<std::size_t>(w.size()));
  for (Eigen::Index f = 0; f < w.rows(); ++f) {
    for (Eigen::Index t = 0; t < w.cols(); ++t) out[f * w.cols() + t] = w(f, t);
  }
  return out;
}

std::vector<float> ConvEncoder::biases(std::size_t layer) const {
  const ConstMatrixMap<float> b = params_.value(2 * layer + 1);
  return {b.data(), b.data() + b.size()};
}

std::string ConvEncoder::id() const {
  const std::string architecture =
      spec_.architecture() + " m" + numbers(spec_.mean) + " s" + numbers(spec_.deviation);
  std::uint32_t crc = crc32c(architecture.data(), architecture.size());
  crc = crc32c(params_.values().data(), params_.values().size() * sizeof(float), crc);
  if (head_) {  // a headless encoder's id is what it always was
    const std::string labels = head_labels_text(*head_);
    crc = crc32c(labels.data(), labels.size(), crc);
    crc = crc32c(head_->weight.data(), head_->weight.size() * sizeof(float), crc);
    crc = crc32c(head_->bias.data(), head_->bias.size() * sizeof(float), crc);
  }
  char hex[9];
  std::snprintf(hex, sizeof(hex), "%08x", crc);
  return spec_.name + "@" + hex;
}

void ConvEncoder::forward(const Matrix<float>& images, ConvEncoderTape& tape) const {
  tape.conv.resize(convs_.size());
  const Matrix<float>* x = &images;
  for (std::size_t i = 0; i < convs_.size(); ++i) {
    convs_[i].forward(params_, *x, tape.conv[i]);
    x = &tape.conv[i].output;
  }
  softmax_.forward(*x, tape.softmax);
}

void ConvEncoder::backward(ConvEncoderTape& tape, const Matrix<float>& d_features,
                           const Matrix<float>* d_maps) {
  Matrix<float> d, d_below;
  softmax_.backward(tape.softmax, d_features, d);
  if (d_maps != nullptr) {
    if (d_maps->rows() != d.rows() || d_maps->cols() != d.cols()) {
      throw std::invalid_argument("encoder backward: the maps' gradient is " +
                                  std::to_string(d_maps->rows()) + "x" +
                                  std::to_string(d_maps->cols()) + ", not " +
                                  std::to_string(d.rows()) + "x" + std::to_string(d.cols()));
    }
    d += *d_maps;
  }
  for (std::size_t i = convs_.size(); i-- > 0;) {
    convs_[i].backward(params_, tape.conv[i], d, i > 0 ? &d_below : nullptr, &params_.grads());
    if (i > 0) std::swap(d, d_below);
  }
}

void ConvEncoder::normalise(const std::uint8_t* rgb, Matrix<float>& out,
                            Eigen::Index column) const {
  const Eigen::Index pixels = spec_.height * spec_.width;
  float* col = out.col(column).data();
  for (Eigen::Index c = 0; c < spec_.channels; ++c) {
    const float scale = 1.0f / (255.0f * spec_.deviation[c]),
                shift = spec_.mean[c] / spec_.deviation[c];
    for (Eigen::Index p = 0; p < pixels; ++p) {
      col[c * pixels + p] = static_cast<float>(rgb[p * 3 + c]) * scale - shift;
    }
  }
}

void ConvEncoder::save(const std::string& path) const {
  std::vector<TensorRecord> tensors;
  for (std::size_t i = 0; i < convs_.size(); ++i) {
    const Conv2dShape& s = convs_[i].shape();
    const std::string name = "conv" + std::to_string(i);
    tensors.push_back(
        tensor(name + ".weight", torch_weights(i), {s.filters, s.channels, s.kernel, s.kernel}));
    tensors.push_back(tensor(name + ".bias", biases(i), {s.filters}));
  }
  std::map<std::string, std::string> metadata = {{"format", kEncoderFile.format},
                                                 {"version", std::to_string(kEncoderFile.version)},
                                                 {"name", spec_.name},
                                                 {"architecture", spec_.architecture()},
                                                 {"mean", numbers(spec_.mean)},
                                                 {"std", numbers(spec_.deviation)},
                                                 {"id", id()}};
  if (head_) {
    const Matrix<float>& w = head_->weight;
    std::vector<float> rows(static_cast<std::size_t>(w.size()));  // row-major, as PyTorch's
    for (Eigen::Index r = 0; r < w.rows(); ++r) {
      for (Eigen::Index c = 0; c < w.cols(); ++c) rows[r * w.cols() + c] = w(r, c);
    }
    tensors.push_back(tensor("head.weight", rows, {w.rows(), w.cols()}));
    tensors.push_back(tensor("head.bias",
                             std::vector<float>(head_->bias.data(), head_->bias.data() + w.rows()),
                             {w.rows()}));
    metadata["head"] = head_labels_text(*head_);
  }
  write_safetensors(path, tensors, metadata);
}

ConvEncoder ConvEncoder::load(const std::string& path) {
  const SafetensorsFile file(path);
  kEncoderFile.check(file);
  ConvEncoderSpec spec = parse_architecture(path, kEncoderFile.metadata(file, "architecture"));
  spec.name = kEncoderFile.metadata(file, "name");
  spec.mean = parse_numbers(path, "mean", kEncoderFile.metadata(file, "mean"));
  spec.deviation = parse_numbers(path, "std", kEncoderFile.metadata(file, "std"));
  ConvEncoder encoder = [&] {
    try {
      return ConvEncoder(spec);
    } catch (const std::invalid_argument& e) {
      throw RuntimeError(path + ": " + e.what());
    }
  }();
  Buffer<float>& values = encoder.params_.values();
  for (std::size_t i = 0; i < encoder.convs_.size(); ++i) {
    const std::string name = "conv" + std::to_string(i);
    const ParameterBlock& w = encoder.params_.blocks()[2 * i];
    const ParameterBlock& b = encoder.params_.blocks()[2 * i + 1];
    const std::vector<float> weight = file.f32(name + ".weight", w.size());
    MatrixMap<float> into(values.data() + w.offset, w.rows, w.cols);
    for (Eigen::Index f = 0; f < w.rows; ++f) {
      for (Eigen::Index t = 0; t < w.cols; ++t) into(f, t) = weight[f * w.cols + t];
    }
    const std::vector<float> bias = file.f32(name + ".bias", b.size());
    std::copy(bias.begin(), bias.end(), values.begin() + b.offset);
  }
  if (file.metadata().count("head") != 0) {
    EncoderLabelHead head = parse_head(path, file.metadata().at("head"));
    const Conv2dShape& last = encoder.convs_.back().shape();
    if (head.map_grid > std::min(last.out_height(), last.out_width())) {
      throw RuntimeError(path + ": the head's map grid " + std::to_string(head.map_grid) +
                         " does not fit the encoder's " + std::to_string(last.out_height()) + "x" +
                         std::to_string(last.out_width()) + " maps");
    }
    const auto labels = static_cast<Eigen::Index>(head.labels.size());
    const Eigen::Index features =
        encoder.outputs() + encoder.convs_.back().shape().filters * head.map_grid * head.map_grid;
    if (file.record("head.weight").shape != std::vector<std::int64_t>{labels, features}) {
      throw RuntimeError(path + ": head.weight is not [" + std::to_string(labels) + ", " +
                         std::to_string(features) + "] (labels, features)");
    }
    const std::vector<float> rows =
        file.f32("head.weight", static_cast<std::size_t>(labels * features));
    head.weight.resize(labels, features);
    for (Eigen::Index r = 0; r < labels; ++r) {
      for (Eigen::Index c = 0; c < features; ++c) head.weight(r, c) = rows[r * features + c];
    }
    const std::vector<float> bias = file.f32("head.bias", static_cast<std::size_t>(labels));
    head.bias = Eigen::Map<const Matrix<float>>(bias.data(), labels, 1);
    try {
      encoder.set_head(std::move(head));
    } catch (const std::invalid_argument& e) {
      throw RuntimeError(path + ": " + e.what());
    }
  }
  const std::string recorded = kEncoderFile.metadata(file, "id");
  if (recorded != encoder.id()) {
    throw RuntimeError(path + ": the encoder's id is " + recorded + " but its weights give " +
                       encoder.id());
  }
  return encoder;
}

}  // namespace ohprl::nn

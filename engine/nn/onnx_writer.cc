#include "engine/nn/onnx_writer.h"

#include <cstring>

#include "engine/core/atomic_file.h"

namespace ohprl::nn {

namespace {

// protobuf's wire format: a key (field number << 3 | wire type), then a varint (type 0), four
// little-endian bytes (type 5) or a length and bytes (type 2)
class Message {
 public:
  void varint(int field, std::uint64_t value) {
    key(field, 0);
    raw_varint(value);
  }
  void signed_varint(int field, std::int64_t value) {
    varint(field, static_cast<std::uint64_t>(value));  // int64: two's complement, not zigzag
  }
  void fixed32(int field, float value) {
    key(field, 5);
    unsigned char b[4];
    std::memcpy(b, &value, 4);  // x86: already little-endian
    bytes_.append(reinterpret_cast<const char*>(b), 4);
  }
  void bytes(int field, const std::string& value) {
    key(field, 2);
    raw_varint(value.size());
    bytes_ += value;
  }
  void message(int field, const Message& m) { bytes(field, m.bytes_); }
  [[nodiscard]] const std::string& str() const noexcept { return bytes_; }

 private:
  void key(int field, int type) { raw_varint(static_cast<std::uint64_t>(field) << 3 | type); }
  void raw_varint(std::uint64_t v) {
    while (v >= 0x80) {
      bytes_.push_back(static_cast<char>((v & 0x7f) | 0x80));
      v >>= 7;
    }
    bytes_.push_back(static_cast<char>(v));
  }
  std::string bytes_;
};

// field numbers from onnx/onnx.proto
constexpr int kFloat = 1, kInt64 = 7;  // TensorProto.DataType

Message attribute(const OnnxAttribute& a) {
  Message m;
  m.bytes(1, a.name);
  switch (a.kind) {
    case OnnxAttribute::Kind::float_value:
      m.fixed32(2, a.f);
      m.varint(20, 1);  // AttributeType FLOAT
      break;
    case OnnxAttribute::Kind::int_value:
      m.signed_varint(3, a.i);
      m.varint(20, 2);  // INT
      break;
    case OnnxAttribute::Kind::ints:
      for (std::int64_t v : a.ints) m.signed_varint(8, v);
      m.varint(20, 7);  // INTS
      break;
  }
  return m;
}

Message node(const OnnxNode& n, std::size_t index) {
  Message m;
  for (const std::string& i : n.inputs) m.bytes(1, i);
  for (const std::string& o : n.outputs) m.bytes(2, o);
  m.bytes(3, n.op + "_" + std::to_string(index));
  m.bytes(4, n.op);
  for (const OnnxAttribute& a : n.attributes) m.message(5, attribute(a));
  return m;
}

Message tensor(const OnnxTensor& t) {
  Message m;
  for (std::int64_t d : t.dims) m.signed_varint(1, d);
  const bool floats = !t.floats.empty();
  m.varint(2, floats ? kFloat : kInt64);
  m.bytes(8, t.name);
  std::string raw;
  if (floats) {
    raw.assign(reinterpret_cast<const char*>(t.floats.data()), t.floats.size() * sizeof(float));
  } else {
    raw.assign(reinterpret_cast<const char*>(t.int64s.data()),
               t.int64s.size() * sizeof(std::int64_t));
  }
  m.bytes(9, raw);  // raw_data, little-endian
  return m;
}

Message value_info(const OnnxValue& v) {
  Message shape;
  for (std::int64_t d : v.dims) {
    Message dim;
    if (d < 0) {
      dim.bytes(2, "batch");  // dim_param
    } else {
      dim.signed_varint(1, d);  // dim_value
    }
    shape.message(1, dim);
  }
  Message tensor_type;
  tensor_type.varint(1, kFloat);  // elem_type
  tensor_type.message(2, shape);
  Message type;
  type.message(1, tensor_type);
  Message m;
  m.bytes(1, v.name);
  m.message(2, type);
  return m;
}

OnnxAttribute ints(std::string name, std::vector<std::int64_t> values) {
  OnnxAttribute a;
  a.name = std::move(name);
  a.kind = OnnxAttribute::Kind::ints;
  a.ints = std::move(values);
  return a;
}

OnnxAttribute integer(std::string name, std::int64_t value) {
  OnnxAttribute a;
  a.name = std::move(name);
  a.i = value;
  return a;
}

}  // namespace

std::string onnx_model_bytes(const OnnxGraph& g) {
  Message graph;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) graph.message(1, node(g.nodes[i], i));
  graph.bytes(2, g.name);
  for (const OnnxTensor& t : g.initializers) graph.message(5, tensor(t));
  for (const OnnxValue& v : g.inputs) graph.message(11, value_info(v));
  for (const OnnxValue& v : g.outputs) graph.message(12, value_info(v));
  Message opset;
  opset.bytes(1, "");
  opset.varint(2, 13);
  Message model;
  model.varint(1, 7);  // ir_version
  model.bytes(2, "ohprl");
  model.message(7, graph);
  model.message(8, opset);
  return model.str();
}

void write_onnx(const std::string& path, const OnnxGraph& graph) {
  write_file_atomically(path, onnx_model_bytes(graph));
}

OnnxGraph encoder_onnx_graph(const ConvEncoder& encoder) {
  const ConvEncoderSpec& spec = encoder.spec();
  OnnxGraph g;
  g.name = spec.name;
  g.inputs.push_back({"images", {-1, spec.channels, spec.height, spec.width}});
  std::string x = "images";
  for (std::size_t i = 0; i < encoder.layers().size(); ++i) {
    const Conv2dShape& s = encoder.layers()[i].shape();
    const std::string name = "conv" + std::to_string(i);
    g.initializers.push_back({name + ".weight",
                              {s.filters, s.channels, s.kernel, s.kernel},
                              encoder.torch_weights(i),
                              {}});
    g.initializers.push_back({name + ".bias", {s.filters}, encoder.biases(i), {}});
    g.nodes.push_back(
        {"Conv",
         {x, name + ".weight", name + ".bias"},
         {name},
         {ints("kernel_shape", {s.kernel, s.kernel}), ints("strides", {s.stride, s.stride}),
          ints("pads", {s.padding, s.padding, s.padding, s.padding})}});
    x = name;
    if (s.relu) {
      g.nodes.push_back({"Relu", {x}, {name + ".relu"}, {}});
      x = name + ".relu";
    }
  }
  // spatial softmax: every channel a row of its pixels, softmax(x / temperature), times the
  // pixels' (x, y) coordinates in [-1, 1]
  const Conv2dShape& last = encoder.layers().back().shape();
  const std::int64_t h = last.out_height(), w = last.out_width(), pixels = h * w;
  g.initializers.push_back({"rows_shape", {2}, {}, {-1, pixels}});
  g.initializers.push_back({"inverse_temperature", {1}, {1.0f / spec.temperature}, {}});
  // [2, pixels], used transposed (transB = 1, written out: OpenCV reads a missing transB as 1)
  OnnxTensor grid{"coordinates", {2, pixels}, {}, {}};
  const auto coordinate = [](std::int64_t i, std::int64_t size) {
    return size == 1 ? 0.0f : -1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(size - 1);
  };
  for (std::int64_t p = 0; p < pixels; ++p) grid.floats.push_back(coordinate(p % w, w));
  for (std::int64_t p = 0; p < pixels; ++p) grid.floats.push_back(coordinate(p / w, h));
  g.initializers.push_back(std::move(grid));
  g.initializers.push_back({"features_shape", {2}, {}, {-1, 2 * last.filters}});
  g.nodes.push_back({"Reshape", {x, "rows_shape"}, {"rows"}, {}});
  g.nodes.push_back({"Mul", {"rows", "inverse_temperature"}, {"logits"}, {}});
  g.nodes.push_back({"Softmax", {"logits"}, {"attention"}, {integer("axis", 1)}});
  g.nodes.push_back({"Gemm", {"attention", "coordinates"}, {"keypoints"}, {integer("transB", 1)}});
  g.nodes.push_back({"Reshape", {"keypoints", "features_shape"}, {"features"}, {}});
  g.outputs.push_back({"features", {-1, 2 * last.filters}});
  return g;
}

}  // namespace ohprl::nn

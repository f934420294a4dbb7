// Writes ONNX files (https://onnx.ai, opset 13) without the protobuf library: the few messages a
// feed-forward graph needs (ModelProto, GraphProto, NodeProto, TensorProto, ValueInfoProto,
// AttributeProto) encoded by hand, as protobuf's wire format is simple. What ohprl exports with
// it: its own image encoder (`ohprl encoder export`), so the encoder runs in other tools and its
// ONNX path (OpenCV's dnn) can be checked against the native one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/nn/conv_encoder.h"

namespace ohprl::nn {

struct OnnxAttribute {
  std::string name;
  enum class Kind { int_value, float_value, ints } kind = Kind::int_value;
  std::int64_t i = 0;
  float f = 0;
  std::vector<std::int64_t> ints;
};

struct OnnxNode {
  std::string op;
  std::vector<std::string> inputs, outputs;
  std::vector<OnnxAttribute> attributes;
};

struct OnnxTensor {
  std::string name;
  std::vector<std::int64_t> dims;
  std::vector<float> floats;         // data type FLOAT when not empty
  std::vector<std::int64_t> int64s;  // else INT64
};

/// A float tensor input or output; a dimension of -1 is the symbolic "batch".
struct OnnxValue {
  std::string name;
  std::vector<std::int64_t> dims;
};

struct OnnxGraph {
  std::string name = "graph";
  std::vector<OnnxNode> nodes;
  std::vector<OnnxTensor> initializers;
  std::vector<OnnxValue> inputs, outputs;
};

/// The serialised ModelProto (IR version 7, opset 13, producer "ohprl").
[[nodiscard]] std::string onnx_model_bytes(const OnnxGraph& graph);
/// Writes it to `path` atomically.
void write_onnx(const std::string& path, const OnnxGraph& graph);

/// The encoder as an ONNX graph: input "images" [batch, 3, H, W] (normalised as the encoder's
/// normalise() does), output "features" [batch, outputs()], the same numbers as forward().
[[nodiscard]] OnnxGraph encoder_onnx_graph(const ConvEncoder& encoder);

}  // namespace ohprl::nn

#include "engine/pipeline/params.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstring>

#include "engine/core/random.h"

namespace ohprl {
namespace {

struct Limits {
  double max_step = 0.05;
  std::vector<double> box = {-1, 1};
  template <class V>
  void visit(V& v) {
    v("max_step", max_step, Spec("m per tick").above(0));
    v("box", box, Spec("bounds").length(2));
  }
};

struct Volume {
  std::string name;
  double radius = 0.1;
  template <class V>
  void visit(V& v) {
    v("name", name, Spec("label").required());
    v("radius", radius, Spec("m").min(0));
  }
};

struct Everything {
  bool on = false;
  std::int32_t count = 3;
  std::uint64_t seed = 1;
  float ratio = 0.5f;
  std::string mode = "trajectory";
  std::vector<std::string> features = {"q", "dq"};
  Limits limits;
  std::vector<Volume> volumes;
  template <class V>
  void visit(V& v) {
    v("on", on, Spec("switch"));
    v("count", count, Spec("how many").range(0, 10));
    v("seed", seed, Spec("seed"));
    v("ratio", ratio, Spec("ratio"));
    v("mode", mode, Spec("mode").one_of({"trajectory", "safe_region"}));
    v("features", features, Spec("names"));
    v("limits", limits, Spec("nested"));
    v("volumes", volumes, Spec("keep-out volumes"));
  }
};

Everything read(const std::string& yaml) {
  const ConfigNode node = ConfigNode::parse_string(yaml, "t.yaml");
  Everything e;
  ParamReader reader(&node, "params", node.mark());
  e.visit(reader);
  reader.finish();
  return e;
}

std::string error_of(const std::string& yaml) {
  try {
    (void)read(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, ReadsEveryKindOfField) {
  const Everything e = read(R"(
on: true
count: 7
seed: 18446744073709551615
ratio: 0.25
mode: safe_region
features: [a, b, c]
limits: {max_step: 0.1, box: [-2, 2]}
volumes:
  - {name: band, radius: 0.2}
  - {name: edge}
)");
  EXPECT_TRUE(e.on);
  EXPECT_EQ(e.count, 7);
  EXPECT_EQ(e.seed, 18446744073709551615ull);
  EXPECT_FLOAT_EQ(e.ratio, 0.25f);
  EXPECT_EQ(e.mode, "safe_region");
  EXPECT_EQ(e.features, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_DOUBLE_EQ(e.limits.max_step, 0.1);
  EXPECT_EQ(e.limits.box, (std::vector<double>{-2, 2}));
  ASSERT_EQ(e.volumes.size(), 2u);
  EXPECT_EQ(e.volumes[1].name, "edge");
  EXPECT_DOUBLE_EQ(e.volumes[1].radius, 0.1);  // default inside a list element
}

TEST(Params, AbsentKeysKeepDefaults) {
  const Everything e = read("count: 2\n");
  EXPECT_EQ(e.count, 2);
  EXPECT_EQ(e.mode, "trajectory");
  EXPECT_DOUBLE_EQ(e.limits.max_step, 0.05);
}

TEST(Params, StrictErrorsNameTheNestedKey) {
  EXPECT_NE(error_of("limits: {max_step: 0}\n")
                .find("params.limits.max_step: value 0.0 is out of "
                      "range: must be > 0.0"),
            std::string::npos);
  EXPECT_NE(error_of("limits: {box: [1, 2, 3]}\n").find("params.limits.box: expected a list of 2"),
            std::string::npos);
  EXPECT_NE(error_of("volumes: [{radius: 1}]\n").find("params.volumes[0].name: missing required"),
            std::string::npos);
  EXPECT_NE(error_of("count: 11\n").find("must be in [0.0, 10.0]"), std::string::npos);
  EXPECT_NE(error_of("count: 3000000000\n").find("does not fit"), std::string::npos);
  EXPECT_NE(error_of("seed: -1\n").find("expected a non-negative integer"), std::string::npos);
  EXPECT_NE(error_of("on: yes\n").find("expected true or false, got 'yes'"), std::string::npos);
  EXPECT_NE(error_of("features: a\n").find("params.features: expected a list, got 'a'"),
            std::string::npos);
  EXPECT_NE(error_of("limits: 3\n").find("expected a map"), std::string::npos);
  EXPECT_NE(error_of("ratio: .nan\n").find("finite number"), std::string::npos);
  EXPECT_NE(error_of("mode: safe\n").find("'safe' is not allowed"), std::string::npos);
  EXPECT_NE(error_of("volumes: [{name: a, radus: 1}]\n").find("did you mean 'radius'"),
            std::string::npos);
}

TEST(Params, WriterEmitsWhatTheReaderReadsBack) {
  Everything e = read("count: 9\nvolumes: [{name: '5'}]\nfeatures: ['true', x]\nratio: 0.1\n");
  YAML::Emitter out;
  out << YAML::BeginMap;
  ParamWriter writer(out);
  e.visit(writer);
  out << YAML::EndMap;
  const Everything back = read(out.c_str());
  EXPECT_EQ(back.count, 9);
  EXPECT_EQ(back.volumes.at(0).name, "5");  // quoted on output, so still a string
  EXPECT_EQ(back.features, (std::vector<std::string>{"true", "x"}));
  EXPECT_EQ(back.ratio, 0.1f);
  EXPECT_EQ(back.limits.box, e.limits.box);
}

TEST(Params, SchemaListsFieldsWithDefaultsAndConstraints) {
  Everything e;
  ParamSchema schema;
  e.visit(schema);
  const auto& rows = schema.rows();
  auto find = [&](const std::string& name) -> const ParamInfo& {
    for (const ParamInfo& r : rows) {
      if (r.name == name) return r;
    }
    throw std::runtime_error("no row " + name);
  };
  EXPECT_EQ(find("count").default_value, "3");
  EXPECT_EQ(find("count").constraints, "in [0.0, 10.0]");
  EXPECT_EQ(find("mode").constraints, "one of: trajectory, safe_region");
  EXPECT_EQ(find("limits.max_step").constraints, "> 0.0");
  EXPECT_EQ(find("features").type, "list of string");
  EXPECT_EQ(find("features").default_value, "[\"q\", \"dq\"]");
}

TEST(ScalarFormat, DoublesSurviveTheRoundTripBitForBit) {
  RandomStream rng(5);
  for (int i = 0; i < 20000; ++i) {
    std::uint64_t bits = rng.next_u64();
    double value;
    std::memcpy(&value, &bits, sizeof value);
    if (!std::isfinite(value)) continue;
    const auto back = parse_double(format_double(value));
    ASSERT_TRUE(back.has_value()) << format_double(value);
    ASSERT_EQ(std::memcmp(&*back, &value, sizeof value), 0) << format_double(value);
  }
  EXPECT_EQ(format_double(4.0), "4.0");
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(1e300), "1e+300");
}

TEST(ScalarFormat, StrictParsing) {
  EXPECT_FALSE(parse_int64("1.0").has_value());
  EXPECT_FALSE(parse_int64("12abc").has_value());
  EXPECT_EQ(parse_int64("+12"), 12);
  EXPECT_FALSE(parse_double("1,5").has_value());
  EXPECT_FALSE(parse_double("inf").has_value());
  EXPECT_FALSE(parse_uint64("-3").has_value());
  EXPECT_TRUE(looks_like_non_string("12"));
  EXPECT_TRUE(looks_like_non_string("null"));
  EXPECT_FALSE(looks_like_non_string("pd_policy"));
}

}  // namespace
}  // namespace ohprl

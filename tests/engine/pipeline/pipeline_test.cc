#include "engine/pipeline/pipeline.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "engine/schedule/world_setup.h"
#include "tests/engine/pipeline/test_registry.h"

namespace ohprl::testing {
namespace {

constexpr const char* kBase = R"(
description: "base"
run: {entities: 3, ticks: 50, seed: 9}
systems:
  - name: first
    type: synthetic
    params: {writes: [Synth0], spin_ns: 0}
  - name: second
    type: synthetic
    phase: act
    params: {reads: [Synth0], writes: [Synth1]}
  - name: third
    type: synthetic
    params: {reads: [Synth1], writes: [Synth2]}
    phase: record
)";

class Pipelines : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir("pipelines");
    write_text(dir_ + "/base.yaml", kBase);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& text) {
    return write_text(dir_ + "/" + name, text);
  }
  std::string dir_;
};

TEST_F(Pipelines, IncludeThenOverrideAFewKeys) {
  const Pipeline p = load_pipeline(file("variant.yaml", R"(
include: base.yaml
run: {ticks: 70}
systems:
  - name: second
    params: {spin_ns: 5}
    period: 2
  - name: fourth
    type: synthetic
    phase: sense
    params: {writes: [Synth3]}
)"),
                                   test_registry());
  EXPECT_EQ(p.run.ticks, 70);
  EXPECT_EQ(p.run.entities, 3);  // inherited
  EXPECT_EQ(p.run.seed, 9u);
  EXPECT_EQ(p.description, "base");
  ASSERT_EQ(p.schedule->size(), 4u);
  const Schedule& s = *p.schedule;
  EXPECT_EQ(s.entry(0).name, "fourth");  // sense comes first
  const SystemEntry& second = s.entry(s.find("second"));
  EXPECT_EQ(second.declaration.period, 2u);
  EXPECT_EQ(second.declaration.phase, Phase::act);  // from the base
  // the patched entry keeps its inherited reads and writes
  EXPECT_EQ(second.declaration.reads.size(), 1u);
  EXPECT_EQ(second.declaration.writes.size(), 1u);
  EXPECT_EQ(p.files.size(), 2u);
}

TEST_F(Pipelines, DisabledEntryIsDropped) {
  const Pipeline p = load_pipeline(file("v.yaml", R"(
include: base.yaml
systems:
  - name: third
    enabled: false
)"),
                                   test_registry());
  EXPECT_EQ(p.schedule->size(), 2u);
  EXPECT_EQ(p.schedule->find("third"), p.schedule->size());
}

TEST_F(Pipelines, ResolvedPipelineLoadsToTheSameThing) {
  const Pipeline original = load_pipeline(file("v.yaml", R"(
include: base.yaml
run: {executor: tbb, workers: 2}
systems:
  - name: second
    params: {spin_ns: 7}
    after: [first]
)"),
                                          test_registry(), {{"run.seed", "123", ""}});
  const std::string resolved = resolved_pipeline_yaml(original);
  EXPECT_EQ(resolved.find("include"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("spin_ns: 7"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("meet_reader: false"), std::string::npos) << "defaults are written";
  EXPECT_NE(resolved.find("seed: 123"), std::string::npos) << "overrides are written";

  const std::string again_path = file("resolved.yaml", resolved);
  const Pipeline again = load_pipeline(again_path, test_registry());
  EXPECT_EQ(again.run.seed, 123u);
  EXPECT_EQ(again.run.workers, 2);
  ASSERT_EQ(again.schedule->size(), original.schedule->size());
  for (std::size_t i = 0; i < again.schedule->size(); ++i) {
    const SystemEntry& a = again.schedule->entry(i);
    const SystemEntry& b = original.schedule->entry(i);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.declaration.phase, b.declaration.phase);
    EXPECT_EQ(a.declaration.period, b.declaration.period);
    EXPECT_EQ(a.declaration.reads, b.declaration.reads);
    EXPECT_EQ(a.declaration.writes, b.declaration.writes);
    EXPECT_EQ(again.schedule->predecessors(i), original.schedule->predecessors(i));
  }
  // and resolving the resolved file changes nothing but the header
  const std::string twice = resolved_pipeline_yaml(again);
  EXPECT_EQ(twice.substr(twice.find("run:")), resolved.substr(resolved.find("run:")));
}

TEST_F(Pipelines, SetOverridesReachIntoSystemsByName) {
  const Pipeline p =
      load_pipeline(dir_ + "/base.yaml", test_registry(),
                    {parse_override("systems.second.period=5"),
                     parse_override("systems.first.params.writes=[Synth0, Synth4]")});
  EXPECT_EQ(p.schedule->entry(p.schedule->find("second")).declaration.period, 5u);
  EXPECT_EQ(p.schedule->entry(p.schedule->find("first")).declaration.writes.size(), 2u);
  try {
    (void)load_pipeline(dir_ + "/base.yaml", test_registry(),
                        {parse_override("systems.nobody.period=5")});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.mark().file, "--set systems.nobody.period=5");
    EXPECT_NE(e.message().find("no system named 'nobody'"), std::string::npos);
  }
  try {
    (void)parse_override("no-equals-sign");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(e.message().find("KEY.PATH=VALUE"), std::string::npos);
  }
}

TEST_F(Pipelines, AnEmptyOverlayChangesNothing) {
  // a variant whose run: and params: lines are all commented out
  const Pipeline p = load_pipeline(file("v.yaml", R"(
include: base.yaml
run:
#  ticks: 5
systems:
  - name: first
    params:
#     spin_ns: 3
)"),
                                   test_registry());
  EXPECT_EQ(p.run.ticks, 50);
  EXPECT_EQ(p.run.seed, 9u);
  EXPECT_EQ(p.schedule->entry(p.schedule->find("first")).declaration.writes.size(), 1u);
}

TEST_F(Pipelines, AVariantEntryWithoutANameIsNamedByItsTypeAndAppended) {
  const Pipeline p = load_pipeline(file("v.yaml", R"(
include: base.yaml
systems:
  - type: synthetic
    params: {writes: [Synth5]}
)"),
                                   test_registry());
  EXPECT_EQ(p.schedule->size(), 4u);
  EXPECT_LT(p.schedule->find("synthetic"), p.schedule->size());
}

TEST_F(Pipelines, EveryPipelineInTheRepositoryLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::string(OHPRL_SOURCE_DIR) + "/pipelines")) {
    if (entry.path().extension() != ".yaml") continue;
    // base/ holds fragments that other files include and methods/ learner overlays that
    // `method:` merges (loaded over every task below), not pipelines of their own
    const std::string folder = entry.path().parent_path().filename().string();
    if (folder == "base" || folder == "methods" || folder == "operators") continue;
    SCOPED_TRACE(entry.path().string());
    const Pipeline p = load_pipeline(entry.path().string(), builtin_registry());
    EXPECT_GT(p.schedule->size(), 0u);
    ++count;
  }
  EXPECT_GE(count, 7);  // demo (3), tasks (3), learn (1)
}

TEST_F(Pipelines, EveryMethodLoadsOverEveryTask) {
  const auto methods = builtin_registry().methods();
  ASSERT_GE(methods.size(), 9u);  // six methods and three ablations
  for (const std::string task : {"press_bell", "push_ball", "move_sandbag"}) {
    for (const auto& [name, description] : methods) {
      SCOPED_TRACE(task + " --method " + name);
      const Pipeline p =
          load_pipeline(std::string(OHPRL_SOURCE_DIR) + "/pipelines/" + task + ".yaml",
                        builtin_registry(), {parse_override("method=" + name)});
      EXPECT_EQ(p.method, name);
      EXPECT_GT(p.schedule->size(), 0u);
    }
  }
}

// the operator's params as a pipeline loaded them, one `key: value` a line
std::string system_params(const Pipeline& p, const std::string& system) {
  for (const Pipeline::DeclaredSystem& d : p.declared) {
    if (d.name != system) continue;
    YAML::Emitter out;
    out << YAML::BeginMap;
    d.params->write(out);
    out << YAML::EndMap;
    return std::string("\n") + out.c_str() + "\n";
  }
  throw std::logic_error("no system " + system);
}

std::string operator_params(const Pipeline& p) {
  for (const Pipeline::DeclaredSystem& d : p.declared) {
    if (d.name != "operator") continue;
    YAML::Emitter out;
    out << YAML::BeginMap;
    d.params->write(out);
    out << YAML::EndMap;
    return std::string("\n") + out.c_str() + "\n";
  }
  throw std::logic_error("no operator");
}

bool sets(const std::string& params, const std::string& line) {
  return params.find("\n" + line + "\n") != std::string::npos;
}

TEST_F(Pipelines, EveryOperatorProfileLoadsOverEveryTaskAndIsNamed) {
  const auto profiles = builtin_registry().operators();
  std::vector<std::string> names;
  for (const auto& [name, description] : profiles) {
    names.push_back(name);
    EXPECT_FALSE(description.empty()) << name;
  }
  for (const char* wanted : {"expert", "realistic", "novice", "careless"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), wanted), names.end()) << wanted;
  }
  for (const std::string task : {"press_bell", "push_ball", "move_sandbag"}) {
    for (const std::string& name : names) {
      SCOPED_TRACE(task + " --operator " + name);
      const Pipeline p =
          load_pipeline(std::string(OHPRL_SOURCE_DIR) + "/pipelines/" + task + ".yaml",
                        builtin_registry(), {parse_override("operator=" + name)});
      EXPECT_EQ(p.operator_profile, name);
      EXPECT_NE(resolved_pipeline_yaml(p).find("operator: " + name), std::string::npos);
    }
  }
}

TEST_F(Pipelines, AnOperatorProfilesTaskSectionAppliesToThatTaskAlone) {
  const auto load = [](const std::string& task, const std::vector<ConfigOverride>& lines) {
    return load_pipeline(std::string(OHPRL_SOURCE_DIR) + "/pipelines/" + task + ".yaml",
                         builtin_registry(), lines);
  };
  const std::vector<ConfigOverride> realistic = {parse_override("operator=realistic")};
  // the realistic profile's Move Sand Bag section: two of the expert's strategies
  EXPECT_TRUE(sets(system_params(load("move_sandbag", realistic), "reference"), "strategies: 2"));
  EXPECT_TRUE(sets(system_params(load("move_sandbag", {}), "reference"), "strategies: 1"));
  // and the other tasks, whose experts have no such parameter, load it unchanged
  EXPECT_TRUE(sets(operator_params(load("press_bell", realistic)), "wrong_prob: 0.15"));
  // a task section with anything but systems is refused with its place
  const std::string dir = (std::filesystem::temp_directory_path() / "ohprl-op-task").string();
  std::filesystem::create_directories(dir + "/operators");
  std::ofstream(dir + "/operators/odd.yaml") << "tasks:\n  press_bell:\n    run: {ticks: 3}\n";
  SystemRegistry registry = builtin_registry();
  registry.set_operators_directory(dir + "/operators");
  try {
    (void)load_pipeline(std::string(OHPRL_SOURCE_DIR) + "/pipelines/press_bell.yaml", registry,
                        {parse_override("operator=odd")});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("operator odd.tasks.press_bell.run"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST_F(Pipelines, AnOperatorProfileSetsTheOperatorAndASetLineAfterItWinsEvenWhenReloaded) {
  const std::string file = std::string(OHPRL_SOURCE_DIR) + "/pipelines/press_bell.yaml";
  const Pipeline expert = load_pipeline(file, builtin_registry());
  EXPECT_EQ(expert.operator_profile, "");
  EXPECT_TRUE(sets(operator_params(expert), "wrong_prob: 0.0"));
  const Pipeline realistic =
      load_pipeline(file, builtin_registry(),
                    {parse_override("operator=realistic"),
                     parse_override("systems.operator.params.correction_gain=0.9")});
  EXPECT_TRUE(sets(operator_params(realistic), "wrong_prob: 0.15")) << operator_params(realistic);
  EXPECT_TRUE(sets(operator_params(realistic), "reaction_median_s: 0.8"));
  EXPECT_TRUE(sets(operator_params(realistic), "correction_gain: 0.9"));
  // the run's resolved file names the profile and keeps the --set line (a resumed run loads it)
  const std::string resolved =
      (std::filesystem::temp_directory_path() / "ohprl-resolved-operator.yaml").string();
  {
    std::ofstream out(resolved);
    out << resolved_pipeline_yaml(realistic);
  }
  const Pipeline again = load_pipeline(resolved, builtin_registry());
  EXPECT_EQ(again.operator_profile, "realistic");
  EXPECT_TRUE(sets(operator_params(again), "correction_gain: 0.9"));
  EXPECT_TRUE(sets(operator_params(again), "wrong_prob: 0.15"));
  // another profile over the resolved file would be named but not merged: refused
  try {
    (void)load_pipeline(resolved, builtin_registry(), {parse_override("operator=careless")});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("resolved pipeline, which has operator 'realistic'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(
      (void)load_pipeline(resolved, builtin_registry(), {parse_override("operator=realistic")}));
  std::filesystem::remove(resolved);
  // an unknown profile names the known ones
  try {
    (void)load_pipeline(file, builtin_registry(), {parse_override("operator=sloppy")});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown operator 'sloppy'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("realistic"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ohprl::testing

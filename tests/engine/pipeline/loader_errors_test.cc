// One test per error class of the pipeline loader, each asserting the reported file, line,
// column and key.
#include <gtest/gtest.h>

#include "engine/pipeline/pipeline.h"
#include "tests/engine/pipeline/test_registry.h"

namespace ohprl::testing {
namespace {

struct Expected {
  int line;
  int column;
  std::string key;
  std::string message_part;
};

class LoaderErrors : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = temp_dir("loader-errors"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string file(const std::string& name, const std::string& text) {
    return write_text(dir_ + "/" + name, text);
  }

  void expect_error(const std::string& path, const Expected& want) {
    try {
      (void)load_pipeline(path, test_registry());
      FAIL() << "expected a ConfigError for " << path;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.mark().file, path) << e.what();
      EXPECT_EQ(e.mark().line, want.line) << e.what();
      EXPECT_EQ(e.mark().column, want.column) << e.what();
      EXPECT_EQ(e.key(), want.key) << e.what();
      EXPECT_NE(e.message().find(want.message_part), std::string::npos) << e.what();
      // the one-line form editors and terminals understand
      const std::string prefix =
          path + ":" + std::to_string(want.line) + ":" + std::to_string(want.column) + ": error: ";
      EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    }
  }

  std::string dir_;
};

constexpr const char* kHeader = "run: {entities: 2, ticks: 10}\nsystems:\n";

TEST_F(LoaderErrors, YamlSyntax) {
  expect_error(file("p.yaml", std::string(kHeader) + "  - type: pd_policy\n"
                                                     "    params: {kp: [1, 2}\n"),
               {4, 23, "", "YAML syntax: illegal flow end"});
}

TEST_F(LoaderErrors, UnknownParameterKeySuggestsTheNearestName) {
  expect_error(file("p.yaml", std::string(kHeader) + "  - name: policy\n"
                                                     "    type: pd_policy\n"
                                                     "    params:\n"
                                                     "      kp: 3.0\n"
                                                     "      kpp: 2.0\n"),
               {7, 7, "systems[policy].params.kpp", "did you mean 'kp'"});
}

TEST_F(LoaderErrors, UnknownEntryKey) {
  expect_error(file("p.yaml", std::string(kHeader) + "  - type: pd_policy\n"
                                                     "    perod: 2\n"),
               {4, 5, "systems[pd_policy].perod", "did you mean 'period'"});
}

TEST_F(LoaderErrors, UnknownTopLevelKey) {
  expect_error(file("p.yaml", "runn: {ticks: 3}\nsystems: []\n"),
               {1, 1, "runn", "unknown key 'runn'; did you mean 'run'"});
}

TEST_F(LoaderErrors, MissingRequiredKey) {
  expect_error(file("p.yaml", std::string(kHeader) + "  - name: aim\n"
                                                     "    type: needs_target\n"
                                                     "    params: {gain: 2.0}\n"),
               {5, 13, "systems[aim].params.target", "missing required key 'target'"});
}

TEST_F(LoaderErrors, MissingSystemType) {
  expect_error(file("p.yaml", std::string(kHeader) + "  - name: nameless\n"
                                                     "    params: {kp: 1.0}\n"),
               {3, 5, "systems[nameless]", "missing required key 'type'"});
}

TEST_F(LoaderErrors, WrongType) {
  expect_error(file("p.yaml", std::string(kHeader) + "  - type: pd_policy\n"
                                                     "    params: {kp: fast}\n"),
               {4, 18, "systems[pd_policy].params.kp", "expected a number, got 'fast'"});
}

TEST_F(LoaderErrors, QuotedNumberIsAString) {
  expect_error(file("p.yaml", "run:\n  ticks: \"500\"\nsystems: []\n"),
               {2, 10, "run.ticks", "got the quoted string \"500\""});
}

TEST_F(LoaderErrors, FractionForAnInteger) {
  expect_error(file("p.yaml", "run:\n  entities: 2.5\nsystems: []\n"),
               {2, 13, "run.entities", "expected an integer"});
}

TEST_F(LoaderErrors, OutOfRangeValue) {
  expect_error(file("p.yaml", std::string(kHeader) + "  - type: pd_policy\n"
                                                     "    params:\n"
                                                     "      kd: -1.5\n"),
               {5, 11, "systems[pd_policy].params.kd", "out of range: must be >= 0.0"});
}

TEST_F(LoaderErrors, NotOneOfTheChoices) {
  expect_error(file("p.yaml", "run: {executor: threads}\nsystems: []\n"),
               {1, 17, "run.executor", "must be one of: serial, tbb"});
}

TEST_F(LoaderErrors, UnknownSystemTypeSuggestsTheNearest) {
  expect_error(file("p.yaml", std::string(kHeader) + "  - name: policy\n"
                                                     "    type: pd_polcy\n"),
               {4, 11, "systems[policy].type", "did you mean 'pd_policy'"});
}

TEST_F(LoaderErrors, CyclicSchedule) {
  expect_error(file("p.yaml", std::string(kHeader) + "  - name: a\n"
                                                     "    type: synthetic\n"
                                                     "    params: {writes: [Synth0]}\n"
                                                     "    after: [b]\n"
                                                     "  - name: b\n"
                                                     "    type: synthetic\n"
                                                     "    params: {writes: [Synth1]}\n"
                                                     "    after: [a]\n"),
               {10, 13, "systems[b].after[0]", "cyclic schedule: a -> b -> a"});
}

TEST_F(LoaderErrors, ComponentReadButNeverWritten) {
  // dynamics reads PointMassCommand, written by policy further down: fine; nothing writes
  // policy's ReachObservation
  expect_error(file("p.yaml", std::string(kHeader) + "  - name: dynamics\n"
                                                     "    type: point_mass_dynamics\n"
                                                     "  - name: policy\n"
                                                     "    type: pd_policy\n"),
               {6, 11, "systems[policy]", "reads component 'ReachObservation', which no system"});
}

TEST_F(LoaderErrors, DuplicateKey) {
  expect_error(file("p.yaml", "run: {ticks: 3}\nrun: {ticks: 4}\nsystems: []\n"),
               {2, 1, "run", "duplicate key (first given at"});
}

TEST_F(LoaderErrors, DuplicateSystemName) {
  expect_error(file("p.yaml", std::string(kHeader) +
                                  "  - {name: x, type: synthetic, params: {writes: [Synth0]}}\n"
                                  "  - {name: x, type: synthetic, params: {writes: [Synth1]}}\n"),
               {4, 5, "systems[x]", "duplicate system name 'x'"});
}

TEST_F(LoaderErrors, UnknownPhase) {
  expect_error(file("p.yaml", std::string(kHeader) + "  - type: synthetic\n"
                                                     "    phase: later\n"
                                                     "    params: {writes: [Synth0]}\n"),
               {4, 12, "systems[synthetic].phase", "must be one of: sense, decide"});
}

TEST_F(LoaderErrors, WorkersWithTheSerialExecutor) {
  expect_error(file("p.yaml", "run:\n  executor: serial\n  workers: 2\nsystems: []\n"),
               {3, 12, "run.workers", "need 'executor: tbb'"});
}

TEST_F(LoaderErrors, AnEntryWithAMisspeltNameSuggestsTheSystemItMeantToChange) {
  file("base.yaml", std::string(kHeader) + "  - {name: controller, type: pd_policy}\n");
  expect_error(file("p.yaml",
                    "include: base.yaml\nsystems:\n  - name: controler\n"
                    "    params: {kp: 2.0}\n"),
               {3, 5, "systems[controler]", "did you mean 'controller'?"});
}

TEST_F(LoaderErrors, ErrorInAnIncludedFileNamesThatFile) {
  const std::string base = file("base.yaml", "run:\n  ticks: 10\n  seeds: 3\nsystems: []\n");
  const std::string child = file("child.yaml", "include: base.yaml\nrun: {ticks: 20}\n");
  try {
    (void)load_pipeline(child, test_registry());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.mark().file, base) << e.what();
    EXPECT_EQ(e.mark().line, 3);
    EXPECT_EQ(e.mark().column, 3);
    EXPECT_EQ(e.key(), "run.seeds");
  }
}

TEST_F(LoaderErrors, MissingIncludedFile) {
  expect_error(file("p.yaml", "include: nowhere.yaml\nsystems: []\n"),
               {1, 10, "include", "cannot open included file"});
}

// found by fuzzing (fuzz/pipeline_fuzz.cc): a name longer than the file system allows made
// resolving the include throw std::filesystem_error out of the loader
TEST_F(LoaderErrors, AnIncludeNameTooLongForTheFileSystemCannotBeOpened) {
  expect_error(file("p.yaml", "include: " + std::string(300, 'a') + ".yaml\nsystems: []\n"),
               {1, 10, "include", "cannot open included file"});
}

TEST_F(LoaderErrors, IncludeCycle) {
  file("a.yaml", "include: b.yaml\nsystems: []\n");
  const std::string b = file("b.yaml", "include: a.yaml\nsystems: []\n");
  try {
    (void)load_pipeline(dir_ + "/a.yaml", test_registry());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.mark().file, b);
    EXPECT_EQ(e.mark().line, 1);
    EXPECT_EQ(e.mark().column, 10);
    EXPECT_NE(e.message().find("include cycle"), std::string::npos);
  }
}

TEST_F(LoaderErrors, DuplicateSystemNameInsideAVariant) {
  file("base.yaml",
       std::string(kHeader) + "  - {name: x, type: synthetic, params: {writes: [Synth0]}}\n");
  expect_error(file("p.yaml",
                    "include: base.yaml\n"
                    "systems:\n"
                    "  - {name: y, type: synthetic, params: {writes: [Synth1]}}\n"
                    "  - {name: y, type: synthetic, params: {writes: [Synth2]}}\n"),
               {4, 5, "systems[y]", "duplicate system name 'y'"});
}

TEST_F(LoaderErrors, ConstructorRejectsACombinationOfValues) {
  expect_error(file("p.yaml", std::string(kHeader) +
                                  "  - type: reach_reset\n"
                                  "    params: {spawn_half_size: 0.1, min_distance: 1.0}\n"),
               {4, 13, "systems[reach_reset].params", "cannot exceed spawn_half_size"});
}

TEST_F(LoaderErrors, IncludeCannotBeSetFromTheCommandLine) {
  const std::string path =
      file("p.yaml", "systems:\n  - type: synthetic\n    params: {writes: [Synth0]}\n");
  try {
    (void)load_pipeline(path, test_registry(), {parse_override("include=other.yaml")});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "include");
  }
}

TEST_F(LoaderErrors, OverrideThroughAScalarIsAnError) {
  const std::string path =
      file("p.yaml", "systems:\n  - type: synthetic\n    params: {writes: [Synth0]}\n");
  try {
    (void)load_pipeline(path, test_registry(),
                        {parse_override("run.ticks=5"), parse_override("run.ticks.x=1")});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "run.ticks.x");
    EXPECT_NE(e.message().find("not a map"), std::string::npos) << e.what();
  }
}

TEST_F(LoaderErrors, CommandLineOverrideIsCheckedToo) {
  const std::string path =
      file("p.yaml", "systems:\n  - type: synthetic\n    params: {writes: [Synth0]}\n");
  try {
    (void)load_pipeline(path, test_registry(), {{"run.ticks", "many", "--ticks many"}});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.mark().file, "--ticks many");
    EXPECT_EQ(e.key(), "run.ticks");
    EXPECT_EQ(std::string(e.what()),
              "--ticks many: error: run.ticks: expected an integer, got 'many'");
  }
}

}  // namespace
}  // namespace ohprl::testing

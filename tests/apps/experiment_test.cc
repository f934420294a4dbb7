// Experiment files and the local backend: strict loading with file:line errors, cells and their
// overrides, --set on the experiment; a 2-cell matrix run with two jobs, run again (nothing to
// do), extended to more steps (each cell resumes from its checkpoint), and a cell made to fail
// at run time (reported with its log, the other one finishes); the results archived without
// checkpoints and collected again.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "engine/core/errors.h"
#include "sessions/experiment.h"
#include "sessions/experiment_cell.h"
#include "sessions/experiment_results.h"
#include "sessions/figure_style.h"
#include "tests/support/shell_command.h"

namespace ohprl::testing {
namespace {

namespace fs = std::filesystem;

using Result = CommandResult;

Result ohprl(const std::string& args) {
  return run_command(std::string(OHPRL_BINARY) + " " + args);
}

class Experiments : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("ohprl-exp-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  // what loading `text` as an experiment file refuses it with ("no error" when it loads)
  std::string error_of(const std::string& text) {
    try {
      (void)sessions::load_experiment(write("bad.yaml", text));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return "no error";
  }
  std::string dir_;
};

constexpr const char* kSmall =
    "description: two short cells\n"
    "tasks: [press_bell]\n"
    "methods: [ohp_rl, hg_dagger]\n"
    "seeds: [3]\n"
    "steps: 150\n"
    "eval_episodes: 2\n"
    "demos: 2\n"
    "overrides:\n"
    "  - {set: [\"systems.sample.params.start_after=1\"]}\n"
    "  - {method: hg_dagger, set: [\"run.updates_per_step=1\"]}\n";

TEST_F(Experiments, CellsAreTheMatrixWithTheirOverridesInFileOrder) {
  const sessions::Experiment e = sessions::load_experiment(write("e.yaml", kSmall));
  ASSERT_EQ(e.cells.size(), 2u);
  EXPECT_EQ(e.cells[0].id, "press_bell/ohp_rl/seed-3");
  EXPECT_EQ(e.cells[1].id, "press_bell/hg_dagger/seed-3");
  ASSERT_EQ(e.cells[0].overrides.size(), 1u);
  ASSERT_EQ(e.cells[1].overrides.size(), 2u);
  EXPECT_EQ(e.cells[1].overrides[1].path, "run.updates_per_step");
  EXPECT_EQ(e.spec.eval_seed, 4242);  // the default: not a training seed
  // --set on the experiment's own keys
  const sessions::Experiment more = sessions::load_experiment(
      dir_ + "/e.yaml", {parse_override("seeds=[5,6]"), parse_override("steps=300")});
  EXPECT_EQ(more.cells.size(), 4u);
  EXPECT_EQ(more.spec.steps, 300);
  EXPECT_EQ(more.cells[3].id, "press_bell/hg_dagger/seed-6");
  // the resolved file loads to the same cells
  const std::string resolved = write("resolved.yaml", sessions::resolved_experiment_yaml(more));
  const sessions::Experiment again = sessions::load_experiment(resolved);
  ASSERT_EQ(again.cells.size(), 4u);
  EXPECT_EQ(again.cells[3].overrides[1].value, "1");
}

TEST_F(Experiments, VariantsAreAnotherAxisWithTheirOwnLinesAndRows) {
  const sessions::Experiment e = sessions::load_experiment(
      write("v.yaml",
            "tasks: [move_sandbag]\n"
            "methods: [silri, ohp_rl]\n"
            "seeds: [0, 1]\n"
            "steps: 100\n"
            "variants:\n"
            "  - {name: trajectory}\n"
            "  - {name: safe_region, set: [\"systems.operator.params.mode=safe_region\"]}\n"
            "overrides:\n"
            "  - {variant: safe_region, set: [\"systems.operator.params.safe_step=0.03\"]}\n"
            "  - {method: silri, set: [\"run.updates_per_step=1\"]}\n"));
  ASSERT_EQ(e.arms.size(), 4u);
  EXPECT_EQ(e.arms[1].label, "silri+safe_region");
  ASSERT_EQ(e.cells.size(), 8u);
  EXPECT_EQ(e.cells[0].id, "move_sandbag/silri+trajectory/seed-0");
  const sessions::ExperimentCell& sr = e.cells[3];
  EXPECT_EQ(sr.id, "move_sandbag/silri+safe_region/seed-1");
  EXPECT_EQ(sr.variant, "safe_region");
  // the variant's line first, then the overrides that apply, in file order
  ASSERT_EQ(sr.overrides.size(), 3u);
  EXPECT_EQ(sr.overrides[0].path, "systems.operator.params.mode");
  EXPECT_EQ(sr.overrides[1].path, "systems.operator.params.safe_step");
  EXPECT_EQ(sr.overrides[2].path, "run.updates_per_step");
  EXPECT_EQ(e.cells[4].overrides.size(), 0u);  // ohp_rl+trajectory: nothing
  // the paper's figures: Table III's + SR rows, the main rows for the trajectory variant
  EXPECT_DOUBLE_EQ(sessions::paper_figure("move_sandbag", "silri", "safe_region")->success, 30);
  EXPECT_DOUBLE_EQ(sessions::paper_figure("move_sandbag", "ohp_rl", "trajectory")->success, 68);
  EXPECT_FALSE(sessions::paper_figure("move_sandbag", "ohp_rl", "noback").has_value());
  // resolved and loaded again: the same cells
  const sessions::Experiment again =
      sessions::load_experiment(write("v2.yaml", sessions::resolved_experiment_yaml(e)));
  ASSERT_EQ(again.cells.size(), 8u);
  EXPECT_EQ(again.cells[3].overrides.size(), 3u);
  // an override naming a variant the file lacks, a name that would break the cell ids
  const std::string base = "tasks: [press_bell]\nmethods: [ohp_rl]\nseeds: [0]\nsteps: 9\n";
  const std::string unknown = error_of(base + "variants: [{name: a}]\noverrides:\n" +
                                       "  - {variant: b, set: [\"run.seed=1\"]}\n");
  EXPECT_NE(unknown.find("bad.yaml:7"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("variant"), std::string::npos) << unknown;
  EXPECT_NE(error_of(base + "variants: [{name: a/b}]\n").find("variants[0].name"),
            std::string::npos);
  EXPECT_NE(error_of(base + "variants: [{name: \"a,b\"}]\n").find("variants[0].name"),
            std::string::npos);
  EXPECT_NE(error_of(base + "variants: [{name: a}, {name: a}]\n").find("listed twice"),
            std::string::npos);
}

TEST(FigureStyle, EachMethodKeepsOneColourAndItsSharedFormTheSame) {
  std::set<int> colours;
  for (const char* m : {"ohp_rl", "hil_serl", "silri", "hg_dagger", "haco", "pvp_star",
                        "ohp_rl_fixed_beta", "ohp_rl_off_target", "ohp_rl_without_rl"}) {
    colours.insert(sessions::method_colour(m));
  }
  EXPECT_EQ(colours.size(), 9u) << "two of the paper's nine methods share a colour";
  EXPECT_EQ(sessions::method_colour("ohp_rl"), 0);  // the first: tab10's blue
  EXPECT_EQ(sessions::method_colour("hil_serl_shared"), sessions::method_colour("hil_serl"));
  EXPECT_EQ(sessions::method_colour("my_method"), sessions::method_colour("my_method"));
  EXPECT_EQ(sessions::task_title("move_sandbag"), "Move Sand Bag");
}

TEST(ExperimentIntervals, WilsonAndBootstrapGiveTheTextbookBounds) {
  // Wilson score interval, z = 1.96, by hand: 50 of 50 -> 1 / (1 + z^2/50) = 0.9287; 28 of 50:
  // (0.56 + z^2/100 -+ z sqrt(0.56 * 0.44 / 50 + z^2/10^4)) / (1 + z^2/50) = [0.4231, 0.6884]
  EXPECT_NEAR(sessions::wilson_interval(50, 50).first, 0.9287, 1e-4);
  EXPECT_DOUBLE_EQ(sessions::wilson_interval(50, 50).second, 1.0);
  EXPECT_NEAR(sessions::wilson_interval(28, 50).first, 0.4231, 1e-4);
  EXPECT_NEAR(sessions::wilson_interval(28, 50).second, 0.6884, 1e-4);
  // the bootstrap of equal values has no width; of 0 and 1 it spans them
  const sessions::Interval same = sessions::bootstrap_mean({0.7, 0.7, 0.7});
  EXPECT_DOUBLE_EQ(same.low, 0.7);
  EXPECT_DOUBLE_EQ(same.high, 0.7);
  const sessions::Interval split = sessions::bootstrap_mean({0.0, 1.0});
  EXPECT_DOUBLE_EQ(split.mean, 0.5);
  EXPECT_DOUBLE_EQ(split.low, 0.0);
  EXPECT_DOUBLE_EQ(split.high, 1.0);
  const sessions::Interval three = sessions::bootstrap_mean({0.2, 0.5, 0.9});
  EXPECT_GT(three.low, 0.2 - 1e-12);
  EXPECT_LT(three.low, three.mean);
  EXPECT_GT(three.high, three.mean);
  EXPECT_LT(three.high, 0.9 + 1e-12);
  ASSERT_TRUE(sessions::paper_figure("push_ball", "ohp_rl"));
  EXPECT_DOUBLE_EQ(sessions::paper_figure("push_ball", "ohp_rl")->success, 70);
}

TEST_F(Experiments, OperatorProfilesAreAnotherAxisLoadedBeforeEveryLine) {
  const sessions::Experiment e = sessions::load_experiment(
      write("o.yaml",
            "tasks: [press_bell]\n"
            "methods: [ohp_rl, hg_dagger]\n"
            "operators: [expert, realistic]\n"
            "seeds: [0]\n"
            "steps: 100\n"
            "variants:\n"
            "  - {name: clean}\n"
            "  - {name: wrong, set: [\"systems.operator.params.wrong_prob=0.5\"]}\n"));
  ASSERT_EQ(e.arms.size(), 8u);  // method x variant x operator
  EXPECT_EQ(e.arms[1].label, "ohp_rl+clean@realistic");
  EXPECT_EQ(e.arms[3].label, "ohp_rl+wrong@realistic");
  ASSERT_EQ(e.cells.size(), 8u);
  const sessions::ExperimentCell& c = e.cells[3];
  EXPECT_EQ(c.id, "press_bell/ohp_rl+wrong@realistic/seed-0");
  EXPECT_EQ(c.operator_profile, "realistic");
  // the profile first (as --operator, merged before any line), then the variant's line
  ASSERT_EQ(c.overrides.size(), 2u);
  EXPECT_EQ(c.overrides[0].path, "operator");
  EXPECT_EQ(c.overrides[0].value, "realistic");
  EXPECT_EQ(c.overrides[1].path, "systems.operator.params.wrong_prob");
  // the resolved file gives the same cells
  const sessions::Experiment again =
      sessions::load_experiment(write("o2.yaml", sessions::resolved_experiment_yaml(e)));
  ASSERT_EQ(again.cells.size(), 8u);
  EXPECT_EQ(again.cells[3].id, c.id);
  // an unknown profile is refused where it is written, naming the known ones
  const std::string unknown = error_of(
      "tasks: [press_bell]\nmethods: [ohp_rl]\noperators: [expert, sloppy]\n"
      "seeds: [0]\nsteps: 9\n");
  EXPECT_NE(unknown.find("bad.yaml:3"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("operators[1]"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("realistic"), std::string::npos) << unknown;
}

TEST_F(Experiments, AVariantThatNamesItsMethodsIsASweepOfTheirSettingAlone) {
  const sessions::Experiment e = sessions::load_experiment(write(
      "s.yaml",
      "tasks: [press_bell]\n"
      "methods: [ohp_rl, hil_serl]\n"
      "seeds: [0]\n"
      "steps: 100\n"
      "variants:\n"
      "  - {name: own}\n"
      "  - {name: lambda5, methods: [ohp_rl], set: [\"systems.guided.params.lambda_pref=5\"]}\n"
      "  - {name: ent1, methods: [hil_serl],\n"
      "     set: [\"systems.base.params.target_entropy_per_dimension=-1\"]}\n"));
  ASSERT_EQ(e.arms.size(), 4u);  // own for both, each method's own sweep value
  EXPECT_EQ(e.arms[0].label, "ohp_rl+own");
  EXPECT_EQ(e.arms[1].label, "ohp_rl+lambda5");
  EXPECT_EQ(e.arms[2].label, "hil_serl+own");
  EXPECT_EQ(e.arms[3].label, "hil_serl+ent1");
  ASSERT_EQ(e.cells.size(), 4u);
  EXPECT_EQ(e.cells[3].overrides.at(0).path, "systems.base.params.target_entropy_per_dimension");
  const sessions::Experiment again =
      sessions::load_experiment(write("s2.yaml", sessions::resolved_experiment_yaml(e)));
  EXPECT_EQ(again.cells.size(), 4u);
  // a method the experiment lacks, and a method no variant covers
  const std::string base = "tasks: [press_bell]\nmethods: [ohp_rl, silri]\nseeds: [0]\nsteps: 9\n";
  const std::string unknown = error_of(base + "variants:\n  - {name: a, methods: [haco]}\n");
  EXPECT_NE(unknown.find("bad.yaml:6"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("variants[0].methods[0]"), std::string::npos) << unknown;
  const std::string dropped = error_of(base + "variants:\n  - {name: a, methods: [silri]}\n");
  EXPECT_NE(dropped.find("'ohp_rl' is in no variant"), std::string::npos) << dropped;
  EXPECT_NE(dropped.find("bad.yaml:2"), std::string::npos) << dropped;
}

TEST(ShippedExperiments, EveryFileInExperimentsLoadsWithEveryCellsPipeline) {
  // loading builds each cell's pipeline with its method, operator and lines: a renamed
  // parameter or overlay breaks this before anyone starts a matrix
  int files = 0;
  for (const auto& entry : fs::directory_iterator(std::string(OHPRL_SOURCE_DIR) + "/experiments")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    try {
      const sessions::Experiment e = sessions::load_experiment(entry.path().string());
      EXPECT_FALSE(e.cells.empty()) << entry.path();
    } catch (const std::exception& error) {
      ADD_FAILURE() << entry.path() << ": " << error.what();
    }
  }
  EXPECT_GE(files, 8);
}

TEST_F(Experiments, MistakesNameTheFileLineAndKey) {
  const std::string base = "tasks: [press_bell]\nmethods: [ohp_rl]\nseeds: [0]\n";
  EXPECT_NE(error_of(base + "steps: 100\nstep: 3\n").find("bad.yaml:5"), std::string::npos);
  EXPECT_NE(error_of(base + "steps: 100\nstep: 3\n").find("did you mean 'steps'"),
            std::string::npos);
  EXPECT_NE(error_of(base).find("missing required key 'steps'"), std::string::npos);
  EXPECT_NE(error_of("tasks: [press_bell]\nmethods: [ohp_rl, hil_serk]\nseeds: [0]\nsteps: 9\n")
                .find("bad.yaml:2"),
            std::string::npos);
  EXPECT_NE(error_of("tasks: [press_bell]\nmethods: [ohp_rl]\nseeds: [0, 0]\nsteps: 9\n")
                .find("listed twice"),
            std::string::npos);
  EXPECT_NE(error_of("tasks: [press_bel]\nmethods: [ohp_rl]\nseeds: [0]\nsteps: 9\n")
                .find("no training pipeline"),
            std::string::npos);
  // an override naming a task the matrix lacks, and one the pipeline refuses
  EXPECT_NE(error_of(base + "steps: 9\noverrides:\n  - {task: push_ball, set: [\"run.seed=1\"]}\n")
                .find("bad.yaml:6"),
            std::string::npos);
  const std::string refused = error_of(
      base + "steps: 9\noverrides:\n  - {set: [\"systems.operator.params.agremeent=1\"]}\n");
  EXPECT_NE(refused.find("bad.yaml:6"), std::string::npos) << refused;
  EXPECT_NE(refused.find("agremeent"), std::string::npos) << refused;
}

TEST_F(Experiments, RunsEveryCellOnceResumesAndReportsAFailureWithoutStoppingTheOthers) {
  const std::string file = write("e.yaml", kSmall), out = dir_ + "/out";
  const Result validate = ohprl("experiment validate " + file);
  ASSERT_EQ(validate.code, 0) << validate.output;
  EXPECT_NE(validate.output.find("2 cells"), std::string::npos) << validate.output;

  const Result run = ohprl("experiment run " + file + " --out " + out + " --jobs 2");
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("2 of 2 cells done"), std::string::npos) << run.output;
  for (const char* cell : {"press_bell/ohp_rl/seed-3", "press_bell/hg_dagger/seed-3"}) {
    EXPECT_TRUE(fs::exists(out + "/" + cell + "/eval/summary.json")) << cell;
    EXPECT_TRUE(fs::exists(out + "/" + cell + "/train/metrics.csv")) << cell;
  }
  const sessions::Experiment e = sessions::load_experiment(out + "/experiment.yaml");
  EXPECT_EQ(sessions::cell_status(e, e.cells[0], out).state, sessions::CellState::done);
  EXPECT_EQ(sessions::cell_status(e, e.cells[0], out).steps, 150);

  // nothing left to do; then more steps: each cell resumes from its checkpoint and is evaluated
  // again
  const Result again = ohprl("experiment run " + file + " --out " + out + " --jobs 2");
  EXPECT_NE(again.output.find("2 already done, 0 to run"), std::string::npos) << again.output;
  const Result collected = ohprl("experiment collect " + out);
  ASSERT_EQ(collected.code, 0) << collected.output;
  std::ifstream results(out + "/results.csv");
  std::string header, row;
  std::getline(results, header);
  EXPECT_EQ(
      header.rfind("task,method,variant,operator,seed,steps,eval_episodes,eval_success_rate", 0),
      0u);
  int rows = 0;
  while (std::getline(results, row)) ++rows;
  EXPECT_EQ(rows, 2);
  EXPECT_NE(collected.output.find("| ohp_rl | 1 |"), std::string::npos) << collected.output;
  EXPECT_NE(collected.output.find("100 / 2.435"), std::string::npos) << collected.output;
  for (const char* curve : {"success", "intervention", "length"}) {
    EXPECT_GT(fs::file_size(out + "/curves_press_bell_" + std::string(curve) + ".png"), 1000u);
  }
  // archived without checkpoints: the same results, done for run and status; a longer
  // experiment finds nothing to extend
  const std::string archive = dir_ + "/archive";
  const Result archived = ohprl("experiment archive " + out + " " + archive);
  ASSERT_EQ(archived.code, 0) << archived.output;
  EXPECT_NE(archived.output.find("2 done cells archived"), std::string::npos) << archived.output;
  for (const fs::directory_entry& f : fs::recursive_directory_iterator(archive)) {
    EXPECT_NE(f.path().extension(), ".safetensors") << f.path();
  }
  const auto text_of = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  fs::remove(archive + "/results.csv");
  ASSERT_EQ(ohprl("experiment collect " + archive).code, 0);
  EXPECT_EQ(text_of(archive + "/results.csv"), text_of(out + "/results.csv"));
  EXPECT_NE(ohprl("experiment status " + archive).output.find("2 done"), std::string::npos);
  const Result over_archive = ohprl("experiment run " + file + " --out " + archive + " --jobs 2");
  EXPECT_NE(over_archive.output.find("2 already done, 0 to run"), std::string::npos)
      << over_archive.output;
  const sessions::Experiment longer_e =
      sessions::load_experiment(archive + "/experiment.yaml", {{"steps", "200", "test"}});
  EXPECT_EQ(sessions::cell_status(longer_e, longer_e.cells[0], archive).state,
            sessions::CellState::pending);
  EXPECT_NE(ohprl("experiment archive " + out).code, 0);

  // a metrics.csv that is not what ohprl wrote is an error naming its file and line, not a crash
  const std::string metrics = out + "/press_bell/hg_dagger/seed-3/train/metrics.csv";
  fs::copy_file(metrics, dir_ + "/metrics.good");
  {
    std::ifstream good(metrics);
    std::string line, last;
    while (std::getline(good, line)) last = line;
    std::ofstream(metrics, std::ios::app) << "12x" << last.substr(last.find(',')) << "\n";
  }
  const Result damaged = ohprl("experiment collect " + out);
  EXPECT_NE(damaged.code, 0) << damaged.output;
  EXPECT_NE(damaged.output.find(metrics + ":"), std::string::npos) << damaged.output;
  EXPECT_NE(damaged.output.find("end_tick '12x' is not a count"), std::string::npos)
      << damaged.output;
  fs::copy_file(dir_ + "/metrics.good", metrics, fs::copy_options::overwrite_existing);

  const Result longer =
      ohprl("experiment run " + file + " --out " + out + " --jobs 2 --set steps=200");
  ASSERT_EQ(longer.code, 0) << longer.output;
  EXPECT_NE(ohprl("experiment status " + out).output.find("2 done"), std::string::npos);
  const std::string log = out + "/press_bell/ohp_rl/seed-3/cell.log";
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("resuming from"), std::string::npos) << text.str();

  // a cell whose training fails is reported with its log; the other one still finishes
  const Result failing = ohprl(
      "experiment run " + file + " --out " + dir_ + "/fail --jobs 2 --set steps=150" +
      " --set 'overrides=[{method: hg_dagger, set: [\"systems.judge.params.time_limit_s=0.3\"]}]'");
  EXPECT_EQ(failing.code, 1) << failing.output;
  EXPECT_NE(failing.output.find("press_bell/hg_dagger/seed-3 failed"), std::string::npos)
      << failing.output;
  EXPECT_TRUE(fs::exists(dir_ + "/fail/press_bell/ohp_rl/seed-3/eval/summary.json"));
}

}  // namespace
}  // namespace ohprl::testing

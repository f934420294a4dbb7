// The Slurm backend: the sbatch script it writes, and a 2-cell experiment submitted to a real
// Slurm (scripts/slurm_local.sh start: Debian's slurm-wlm on this machine), run and collected.
// With OHPRL_REQUIRE_SLURM=1 (scripts/test.sh sets it after starting the cluster) a Slurm that
// does not answer fails the test; without it the test says how to start one and skips.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "sessions/experiment.h"
#include "sessions/experiment_slurm.h"
#include "tests/support/shell_command.h"

namespace ohprl::testing {
namespace {

namespace fs = std::filesystem;

CommandResult ohprl(const std::string& args) {
  return run_command(std::string(OHPRL_BINARY) + " " + args);
}

class SlurmExperiments : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("ohprl-slurm-exp-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = dir_ + "/e.yaml";
    std::ofstream(file_) << "description: two short cells on Slurm\n"
                            "tasks: [press_bell]\n"
                            "methods: [ohp_rl, hg_dagger]\n"
                            "seeds: [4]\n"
                            "steps: 150\n"
                            "eval_episodes: 2\n"
                            "demos: 2\n"
                            "overrides:\n"
                            "  - {set: [\"systems.sample.params.start_after=1\"]}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_, file_;
};

TEST_F(SlurmExperiments, TheScriptRunsOneCellPerArrayTaskWithTheRequestedResources) {
  sessions::SlurmRunRequest request;
  request.out = "/shared/it's here";
  request.experiment_file = request.out + "/experiment.yaml";
  request.binary = "/opt/ohprl/bin/ohprl";
  request.partition = "gpu";
  request.time = "02:00:00";
  request.cpus = 4;
  const std::string script = sessions::sbatch_script(request, "ohprl-t", 6);
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
  for (const char* line :
       {"#SBATCH --array=0-5\n", "#SBATCH --cpus-per-task=4\n", "#SBATCH --partition=gpu\n",
        "#SBATCH --time=02:00:00\n", "--workers 4",
        "'/opt/ohprl/bin/ohprl' experiment cell '/shared/it'\\''s here/experiment.yaml'"}) {
    EXPECT_NE(script.find(line), std::string::npos) << line << "\n" << script;
  }
  // no path in an #SBATCH line: sbatch splits those at spaces
  std::istringstream lines(script);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("#SBATCH", 0) == 0) {
      EXPECT_EQ(line.find("/shared"), std::string::npos) << line;
    }
  }
  // the paths go on sbatch's command line, whole; a % in them doubled (sbatch expands %)
  request.out = "/shared/100% sure";
  const std::vector<std::string> options = sessions::sbatch_path_options(request, "ohprl-t");
  ASSERT_EQ(options.size(), 3u);
  EXPECT_EQ(options[0], "--job-name=ohprl-t");
  EXPECT_EQ(options[1], "--chdir=/shared/100% sure");
  EXPECT_EQ(options[2], "--output=/shared/100%% sure/slurm/%A_%a.out");
  request.partition.clear();
  request.time.clear();
  const std::string defaults = sessions::sbatch_script(request, "ohprl-t", 1);
  EXPECT_EQ(defaults.find("--partition"), std::string::npos);
  EXPECT_EQ(defaults.find("--time"), std::string::npos);
  EXPECT_NE(defaults.find("#SBATCH --array=0-0\n"), std::string::npos);
}

TEST_F(SlurmExperiments, NoSubmitWritesTheArrayOfUnfinishedCells) {
  const std::string out = dir_ + "/script-only";
  const CommandResult r =
      ohprl("experiment run " + file_ + " --out " + out + " --backend slurm --no-submit --cpus 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("not submitted"), std::string::npos) << r.output;
  EXPECT_EQ(read_whole_file(out + "/slurm/cells.txt"),
            "press_bell/ohp_rl/seed-4\npress_bell/hg_dagger/seed-4\n");
  EXPECT_NE(read_whole_file(out + "/slurm/experiment.sbatch").find("#SBATCH --array=0-1\n"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out + "/slurm/jobs"));
  const CommandResult local_flag =
      ohprl("experiment run " + file_ + " --out " + out + " --partition gpu");
  EXPECT_EQ(local_flag.code, 2) << local_flag.output;
  EXPECT_NE(local_flag.output.find("--partition is for --backend slurm"), std::string::npos);
}

TEST_F(SlurmExperiments, ASubmittedMatrixRunsOnSlurmAndIsCollected) {
  const bool required = std::getenv("OHPRL_REQUIRE_SLURM") != nullptr &&
                        std::string(std::getenv("OHPRL_REQUIRE_SLURM")) == "1";
  const CommandResult up = run_command("sinfo -h -o %T");
  const bool answers = up.code == 0 && (up.output.find("idle") != std::string::npos ||
                                        up.output.find("mixed") != std::string::npos ||
                                        up.output.find("alloc") != std::string::npos);
  if (!answers) {
    if (required) FAIL() << "OHPRL_REQUIRE_SLURM=1 but Slurm does not answer: " << up.output;
    GTEST_SKIP() << "no Slurm answers (sinfo: " << up.output
                 << "); start one: scripts/slurm_local.sh start && export "
                    "SLURM_CONF=/tmp/ohprl-slurm/slurm.conf";
  }
  const std::string out = dir_ + "/slurm run";  // a space: sbatch's arguments, not #SBATCH lines
  const CommandResult submitted =
      ohprl("experiment run " + file_ + " --out '" + out + "' --backend slurm --time 00:20:00");
  ASSERT_EQ(submitted.code, 0) << submitted.output;
  ASSERT_NE(submitted.output.find("submitted slurm job"), std::string::npos) << submitted.output;
  // a second submission while the first is queued would run the same cells twice
  const CommandResult twice =
      ohprl("experiment run " + file_ + " --out '" + out + "' --backend slurm");
  const CommandResult local = ohprl("experiment run " + file_ + " --out '" + out + "'");
  EXPECT_NE(twice.code, 0) << twice.output;
  EXPECT_NE(twice.output.find("is still queued or running"), std::string::npos) << twice.output;
  EXPECT_NE(local.code, 0) << local.output;  // nor may the local backend run them beside it
  EXPECT_NE(local.output.find("is still queued or running"), std::string::npos) << local.output;

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(15);
  std::string status;
  while (std::chrono::steady_clock::now() < deadline) {
    status = ohprl("experiment status '" + out + "'").output;
    if (status.find("2 done") != std::string::npos &&
        status.find("slurm job") == std::string::npos) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::seconds(2));
  }
  ASSERT_NE(status.find("2 cells: 2 done"), std::string::npos) << status;
  const std::string job = read_whole_file(out + "/slurm/jobs");
  ASSERT_FALSE(job.empty());
  const std::string id = job.substr(0, job.find('\n'));
  for (const char* cell : {"press_bell/ohp_rl/seed-4", "press_bell/hg_dagger/seed-4"}) {
    const std::string dir = out + "/" + cell;
    EXPECT_EQ(read_whole_file(dir + "/cell.exit"), "0\n") << cell;
    EXPECT_NE(read_whole_file(dir + "/cell.log").find("== slurm job " + id + "_"),
              std::string::npos)
        << cell;
    EXPECT_TRUE(fs::exists(dir + "/train/checkpoint.safetensors")) << cell;
  }
  EXPECT_TRUE(fs::exists(out + "/slurm/" + id + "_0.out"));
  const CommandResult collected = ohprl("experiment collect '" + out + "'");
  ASSERT_EQ(collected.code, 0) << collected.output;
  EXPECT_NE(read_whole_file(out + "/results.csv").find("press_bell,hg_dagger,,,4,150"),
            std::string::npos)
      << read_whole_file(out + "/results.csv");
  // done: a new submission has nothing to run
  const CommandResult again =
      ohprl("experiment run " + file_ + " --out '" + out + "' --backend slurm");
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("nothing to submit"), std::string::npos) << again.output;
}

}  // namespace
}  // namespace ohprl::testing

// ohprl train killed the hard way: SIGKILL at a random moment and inside a checkpoint's rotation,
// and a full disk during a checkpoint's write. Each time a whole checkpoint survives, `--resume`
// continues from the newest one with everything it held, and metrics.csv ends up holding every
// episode once.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "engine/nn/safetensors.h"
#include "tests/support/shell_command.h"

namespace {

namespace fs = std::filesystem;

using ohprl::testing::run_command;
using Result = ohprl::testing::CommandResult;

Result shell(const std::string& command) {
  return run_command(command);
}

std::string read_file(const std::string& path) {
  return ohprl::testing::read_whole_file(path);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

long column_of(const std::string& row, int column) {
  std::istringstream cells(row);
  std::string cell;
  for (int c = 0; c <= column; ++c) std::getline(cells, cell, ',');
  return std::stol(cell);
}

// Press Bell with one learner update per step from the first step and a checkpoint every 60
// steps, so that checkpoints come often and their contents are exact
std::string training(const std::string& out, long ticks) {
  return std::string(OHPRL_BINARY) + " train " + OHPRL_SOURCE_DIR +
         "/pipelines/press_bell.yaml --demos 2 --ticks " + std::to_string(ticks) +
         " --set run.updates_per_step=1 --set systems.sample.params.start_after=1"
         " --set run.checkpoint_every=60 --out " +
         out;
}

std::int64_t tick_of(const std::string& checkpoint) {
  return ohprl::nn::SafetensorsFile(checkpoint).i64("world.tick", 1)[0];
}

class Crash : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("ohprl-crash-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // resumes `out` to `ticks` and checks what the resume must keep: the checkpoint it started
  // from (`kept`, copied before) is a prefix of the final one, tensor by tensor, and metrics.csv
  // holds the killed run's episodes up to that checkpoint, then the new ones, each once
  void resume_and_check(const std::string& out, const std::string& kept,
                        const std::vector<std::string>& killed_rows, long ticks) {
    const std::int64_t tick = tick_of(kept);
    const Result resumed = shell(std::string(OHPRL_BINARY) + " train --resume " + out +
                                 " --ticks " + std::to_string(ticks));
    ASSERT_EQ(resumed.code, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("at step " + std::to_string(tick)), std::string::npos)
        << resumed.output;
    const ohprl::nn::SafetensorsFile before(kept);
    const ohprl::nn::SafetensorsFile after(out + "/checkpoint.safetensors");
    EXPECT_EQ(after.i64("world.tick", 1)[0], ticks);
    for (const char* name :
         {"online/obs", "online/action", "online/reward", "online/next_obs", "preference/obs",
          "preference/action", "preference/weak_action", "episodes/fields"}) {
      const std::vector<unsigned char>& a = before.record(name).bytes;
      const std::vector<unsigned char>& b = after.record(name).bytes;
      ASSERT_GE(b.size(), a.size()) << name;
      EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin())) << name;
    }
    const std::vector<std::string> rows = lines_of(read_file(out + "/metrics.csv"));
    ASSERT_FALSE(rows.empty());
    std::size_t in_checkpoint = 0;  // the killed run's rows of episodes that ended before it
    for (std::size_t i = 1; i < killed_rows.size(); ++i) {
      if (column_of(killed_rows[i], 0) < tick) ++in_checkpoint;
    }
    // appended as they ended: the killed run's file held at least the checkpoint's episodes
    EXPECT_EQ(static_cast<std::int64_t>(in_checkpoint), before.record("episodes/fields").shape[0]);
    ASSERT_GT(rows.size(), in_checkpoint + 1);
    EXPECT_EQ(rows[0], killed_rows[0]);
    for (std::size_t i = 1; i <= in_checkpoint; ++i) EXPECT_EQ(rows[i], killed_rows[i]) << i;
    std::set<std::pair<long, long>> seen;  // (entity, episode)
    long last_end = -1;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      EXPECT_TRUE(seen.insert({column_of(rows[i], 1), column_of(rows[i], 2)}).second) << rows[i];
      EXPECT_GE(column_of(rows[i], 0), last_end) << rows[i];
      last_end = column_of(rows[i], 0);
    }
  }

  std::string dir_;
};

TEST_F(Crash, ASigkilledRunResumesFromItsNewestCheckpoint) {
  const std::string out = dir_ + "/killed";
  std::vector<std::string> args;
  std::istringstream words(training(out, 100000000));
  for (std::string w; words >> w;) args.push_back(w);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(99);
  }
  // a few checkpoints in, at no moment in particular
  for (int i = 0; i < 2400 && !fs::exists(out + "/checkpoint.previous.safetensors"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_TRUE(fs::exists(out + "/checkpoint.safetensors") ||
              fs::exists(out + "/checkpoint.next.safetensors"));
  const std::vector<std::string> killed_rows = lines_of(read_file(out + "/metrics.csv"));
  ASSERT_GT(killed_rows.size(), 1u);
  EXPECT_EQ(read_file(out + "/metrics.csv").back(), '\n');  // whole rows only
  // the newest whole checkpoint: the one a resume must start from
  const std::string newest = fs::exists(out + "/checkpoint.next.safetensors")
                                 ? out + "/checkpoint.next.safetensors"
                                 : out + "/checkpoint.safetensors";
  fs::copy_file(newest, dir_ + "/kept.safetensors");
  EXPECT_EQ(tick_of(dir_ + "/kept.safetensors") % 60, 0);
  resume_and_check(out, dir_ + "/kept.safetensors", killed_rows,
                   tick_of(dir_ + "/kept.safetensors") + 100);
}

// killed inside the second checkpoint: after its file is whole but before it is renamed in, and
// between the two renames (no checkpoint.safetensors at all for a moment)
class CrashAt : public Crash, public ::testing::WithParamInterface<const char*> {};

TEST_P(CrashAt, AKillInsideACheckpointsRotationResumesFromTheNewOne) {
  const char* point = GetParam();
  const std::string out = dir_ + "/" + std::string(point).substr(0, 18);
  const Result killed = shell(std::string("OHPRL_KILL_AT=") + point + " " + training(out, 600));
  EXPECT_TRUE(killed.code == -1 || killed.code == 128 + SIGKILL) << killed.output;
  ASSERT_TRUE(fs::exists(out + "/checkpoint.next.safetensors"));
  EXPECT_EQ(tick_of(out + "/checkpoint.next.safetensors"), 120);
  fs::copy_file(out + "/checkpoint.next.safetensors", dir_ + "/kept.safetensors",
                fs::copy_options::overwrite_existing);
  resume_and_check(out, dir_ + "/kept.safetensors", lines_of(read_file(out + "/metrics.csv")), 200);
  EXPECT_FALSE(fs::exists(out + "/checkpoint.next.safetensors"));
  EXPECT_EQ(tick_of(out + "/checkpoint.previous.safetensors"), 180);
}

INSTANTIATE_TEST_SUITE_P(Points, CrashAt,
                         ::testing::Values("checkpoint_written:2", "checkpoint_rotation:2"));

// files may not grow past a size between the first checkpoint's and the second's (a size-limited
// file, as a full disk would): the second write fails, naming its file, the first checkpoint is
// left as it was, and the run resumes from it once there is room
TEST_F(Crash, AFullDiskDuringACheckpointKeepsThePreviousOne) {
  const std::string whole = dir_ + "/whole";
  const Result reference = shell(training(whole, 120));
  ASSERT_EQ(reference.code, 0) << reference.output;
  const auto first = fs::file_size(whole + "/checkpoint.previous.safetensors");
  const auto second = fs::file_size(whole + "/checkpoint.safetensors");
  ASSERT_GT(second, first + 4096);
  const std::string out = dir_ + "/full";
  // bash's ulimit -f counts 1024-byte blocks; SIGXFSZ ignored, the write fails with EFBIG
  const std::string limit = std::to_string((first + (second - first) / 2) / 1024);
  const Result full =
      shell("bash -c \"trap '' XFSZ; ulimit -f " + limit + "; exec " + training(out, 600) + "\"");
  EXPECT_EQ(full.code, 1) << full.output;
  EXPECT_NE(full.output.find(out + "/checkpoint.next.safetensors"), std::string::npos)
      << full.output;
  // the first checkpoint, bit for bit as the run without a limit wrote it (sync training)
  EXPECT_EQ(read_file(out + "/checkpoint.safetensors"),
            read_file(whole + "/checkpoint.previous.safetensors"));
  EXPECT_FALSE(fs::exists(out + "/checkpoint.next.safetensors"));
  fs::copy_file(out + "/checkpoint.safetensors", dir_ + "/kept.safetensors");
  resume_and_check(out, dir_ + "/kept.safetensors", lines_of(read_file(out + "/metrics.csv")), 180);
}

}  // namespace

// The tsan preset's own check that it can fail: two systems the graph lets run together write
// one variable no declaration mentions, and ThreadSanitizer must report it. The tbb executor's
// file is built without instrumentation and tells TSan the graph's edges itself
// (engine/schedule/thread_sanitizer.h); too many edges would hide this race, too few would
// report the ordered pair below. Only in the tsan build (tests/CMakeLists.txt).
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include <oneapi/tbb/info.h>

#include "engine/core/system.h"
#include "engine/core/world.h"
#include "engine/schedule/executor.h"
#include "engine/schedule/schedule.h"
#include "engine/schedule/world_setup.h"

namespace ohprl::testing {
namespace {

long unguarded = 0;  // shared by the systems below behind the scheduler's back

class UnguardedWriter : public System {
 public:
  void declare(Declaration& d) const override { d.in_phase(Phase::decide); }
  void run(SystemContext&) const override {
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // let the other one start
    unguarded = unguarded + 1;
  }
};

void run_two_writers(bool ordered) {
  std::vector<SystemEntry> entries(2);
  for (int i = 0; i < 2; ++i) {
    entries[i].name = i == 0 ? "first" : "second";
    entries[i].type = "unguarded_writer";
    entries[i].system = std::make_shared<UnguardedWriter>();
    entries[i].system->declare(entries[i].declaration);
  }
  if (ordered) entries[1].after.push_back({"first", {}});
  const Schedule schedule(std::move(entries));
  World world(1, 3);
  populate_world(schedule, world);
  auto executor = make_executor(schedule, {ExecutorKind::tbb, 2, nullptr});
  executor->run(world, 200);
}

// run in a child process by the tests below (a reported race ends the process)
TEST(DISABLED_Races, Unordered) {
  run_two_writers(false);
}
TEST(DISABLED_Races, Ordered) {
  run_two_writers(true);
}

std::string run_child(const std::string& test, int& status) {
  const std::string command =
      "/proc/" + std::to_string(::getpid()) +
      "/exe --gtest_also_run_disabled_tests --gtest_filter=DISABLED_Races." + test + " 2>&1";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  status = ::pclose(pipe);
  return out;
}

TEST(ThreadSanitizer, ReportsTwoSystemsTheGraphRunsTogetherWritingOneVariable) {
  if (oneapi::tbb::info::default_concurrency() < 2) {
    GTEST_SKIP() << "this process may use only one CPU: tbb runs both systems on one thread";
  }
  int status = 0;
  const std::string out = run_child("Unordered", status);
  EXPECT_NE(status, 0) << out;
  EXPECT_NE(out.find("ThreadSanitizer: data race"), std::string::npos) << out;
  EXPECT_NE(out.find("::unguarded'"), std::string::npos) << out;  // the variable named
}

TEST(ThreadSanitizer, IsQuietWhenTheGraphOrdersThem) {
  int status = 0;
  const std::string out = run_child("Ordered", status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_EQ(out.find("ThreadSanitizer"), std::string::npos) << out;
}

}  // namespace
}  // namespace ohprl::testing

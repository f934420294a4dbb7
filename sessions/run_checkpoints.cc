#include "sessions/run_checkpoints.h"

#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "systems/learn/checkpoint.h"

namespace ohprl::sessions {
namespace {

namespace fs = std::filesystem;

std::string next_checkpoint_path(const std::string& directory) {
  return directory + "/checkpoint.next.safetensors";
}

// crash tests: OHPRL_KILL_AT=<point>[:<n>] kills the process there the n-th time (default the
// first), as a power cut would
void kill_if_asked(const std::string& point) {
  const char* asked = std::getenv("OHPRL_KILL_AT");
  if (asked == nullptr) return;
  const std::string wanted(asked);
  if (wanted.rfind(point, 0) != 0) return;
  const std::string count = wanted.substr(point.size());
  if (!count.empty() && count[0] != ':') return;
  static int passes = 0;
  const int n = count.size() > 1 && count[0] == ':' ? std::atoi(count.c_str() + 1) : 1;
  if (++passes == n) ::raise(SIGKILL);
}

// next -> newest, newest -> previous; either step may already have happened
void rotate(const std::string& directory) {
  const std::string newest = checkpoint_path(directory), next = next_checkpoint_path(directory);
  if (fs::exists(newest)) rename_durably(newest, previous_checkpoint_path(directory));
  kill_if_asked("checkpoint_rotation");
  rename_durably(next, newest);
}

}  // namespace

std::string checkpoint_path(const std::string& directory) {
  return directory + "/checkpoint.safetensors";
}

std::string previous_checkpoint_path(const std::string& directory) {
  return directory + "/checkpoint.previous.safetensors";
}

void save_run_checkpoint(const std::string& directory, const World& world) {
  learn::save_checkpoint(next_checkpoint_path(directory), world);
  kill_if_asked("checkpoint_written");
  rotate(directory);
}

bool has_run_checkpoint(const std::string& directory) {
  return fs::exists(checkpoint_path(directory)) || fs::exists(next_checkpoint_path(directory)) ||
         fs::exists(previous_checkpoint_path(directory));
}

std::string load_run_checkpoint(const std::string& directory, World& world) {
  // what a kill during a write left: a temporary file, never renamed, so never read
  std::error_code ignored;
  for (const auto& entry : fs::directory_iterator(directory, ignored)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("checkpoint.", 0) == 0 && name.find(".tmp.") != std::string::npos) {
      fs::remove(entry.path(), ignored);
    }
  }
  // a whole next file is newer than the others: the crash came before its rotation finished
  if (fs::exists(next_checkpoint_path(directory))) rotate(directory);
  std::string first_error;
  for (const std::string& path :
       {checkpoint_path(directory), previous_checkpoint_path(directory)}) {
    if (!fs::exists(path)) continue;
    try {
      learn::load_checkpoint(path, world);
      std::cerr << "resuming from " << path << " at step " << world.tick() << "\n";
      return path;
    } catch (const std::exception& e) {
      if (!first_error.empty()) break;
      first_error = e.what();
      std::cerr << "ohprl: cannot resume from " << path << ": " << first_error << "\n";
    }
  }
  if (first_error.empty()) throw UsageError("no checkpoint in '" + directory + "'");
  throw RuntimeError(first_error);
}

}  // namespace ohprl::sessions

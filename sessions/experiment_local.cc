#include "sessions/experiment_local.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>
#include <vector>

#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "engine/run/stop_signal.h"
#include "sessions/experiment_cell.h"

namespace ohprl::sessions {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// `ohprl experiment cell FILE --out OUT --cell ID --workers W`, output appended to cell.log
pid_t start_cell(const std::string& binary, const LocalRunRequest& request,
                 const ExperimentCell& cell, int workers) {
  const std::string dir = cell_directory(request.out, cell);
  create_directories(dir);
  std::vector<std::string> args = {
      binary,   "experiment", "cell",      request.experiment_file, "--out", request.out,
      "--cell", cell.id,      "--workers", std::to_string(workers)};
  const std::string log = dir + "/cell.log";
  const pid_t child = ::fork();
  if (child < 0) throw RuntimeError("cannot start a process for " + cell.id);
  if (child == 0) {
    ::setpgid(0, 0);  // Ctrl-C reaches the runner only; it passes one SIGTERM on
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
    }
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  ::setpgid(child, child);
  return child;
}

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

std::string last_lines(const std::string& path, std::size_t count) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (f == nullptr) return "";
  std::vector<std::string> lines;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, f) != nullptr) {
    lines.emplace_back(buffer);
    if (lines.size() > count) lines.erase(lines.begin());
  }
  std::fclose(f);
  std::string out;
  for (const std::string& l : lines) out += "    " + l;
  return out;
}

}  // namespace

int run_local(const Experiment& experiment, const LocalRunRequest& request) {
  install_stop_handlers();
  const std::string binary = request.binary.empty() ? ohprl_executable() : request.binary;
  const int cores = request.cores > 0
                        ? request.cores
                        : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int jobs = std::max(1, request.jobs);
  const int workers = std::max(1, cores / jobs);

  std::vector<const ExperimentCell*> waiting;
  std::size_t done = 0, failed = 0;
  for (const ExperimentCell& cell : experiment.cells) {
    if (cell_status(experiment, cell, request.out).state == CellState::done) {
      ++done;
    } else {
      waiting.push_back(&cell);
    }
  }
  const std::size_t total = experiment.cells.size();
  std::cerr << "experiment: " << total << " cells, " << done << " already done, " << waiting.size()
            << " to run, " << jobs << " at a time with " << workers
            << (workers == 1 ? " worker" : " workers") << " each\n";

  struct Running {
    const ExperimentCell* cell;
    Clock::time_point started;
  };
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  double finished_seconds = 0.0;
  std::size_t finished_here = 0;
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  auto last_report = Clock::now() - std::chrono::hours(1);
  bool stopping = false;

  auto report = [&](bool force) {
    const auto now = Clock::now();
    if (!force && now - last_report < std::chrono::seconds(terminal ? 2 : 60)) return;
    last_report = now;
    const std::size_t left = total - done - failed;
    std::string eta = "?";
    if (finished_here > 0) {  // from the cells this runner saw through
      const double per_cell = finished_seconds / static_cast<double>(finished_here);
      eta = clock_text(per_cell * static_cast<double>(left) / jobs);
    }
    std::fprintf(stderr, terminal ? "\r%s" : "%s\n",
                 ("cells: " + std::to_string(done) + "/" + std::to_string(total) + " done, " +
                  std::to_string(running.size()) + " running, " + std::to_string(failed) +
                  " failed  ETA " + eta + "   ")
                     .c_str());
  };

  while (true) {
    if (stop_requested() && !stopping) {
      stopping = true;
      for (const auto& [pid, r] : running) ::kill(pid, SIGTERM);
      std::cerr << "\nexperiment: stopping; the running cells write their checkpoints\n";
    }
    while (!stopping && running.size() < static_cast<std::size_t>(jobs) && next < waiting.size()) {
      const ExperimentCell* cell = waiting[next++];
      const std::string exit_file = cell_directory(request.out, *cell) + "/cell.exit";
      std::error_code ignored;
      fs::remove(exit_file, ignored);
      running[start_cell(binary, request, *cell, workers)] = {cell, Clock::now()};
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      report(false);
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Running r = it->second;
    running.erase(it);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    const std::string dir = cell_directory(request.out, *r.cell);
    write_file_atomically(dir + "/cell.exit", std::to_string(code) + "\n");
    if (code == 0) {
      ++done;
      ++finished_here;
      finished_seconds += std::chrono::duration<double>(Clock::now() - r.started).count();
    } else if (code != 130 || !stopping) {
      ++failed;
      std::cerr << (terminal ? "\n" : "") << "experiment: " << r.cell->id << " failed (exit "
                << code << "); the end of " << dir << "/cell.log:\n"
                << last_lines(dir + "/cell.log", 8);
    }
    report(true);
  }
  if (terminal) std::cerr << "\n";
  std::cerr << "experiment: " << done << " of " << total << " cells done"
            << (failed > 0 ? ", " + std::to_string(failed) + " failed" : std::string()) << "\n";
  if (stopping) return 130;
  return failed > 0 ? 1 : 0;
}

}  // namespace ohprl::sessions

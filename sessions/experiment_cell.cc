#include "sessions/experiment_cell.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "engine/core/errors.h"
#include "engine/nn/safetensors.h"
#include "sessions/evaluation_session.h"
#include "sessions/experiment_archive.h"
#include "sessions/run_checkpoints.h"
#include "sessions/training_session.h"

namespace ohprl::sessions {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// "ticks" of a run's summary.json, or -1
std::int64_t summary_ticks(const std::string& path) {
  const std::string text = read_text(path);
  const std::string key = "\"ticks\": ";
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return -1;
  try {
    return std::stoll(text.substr(at + key.size()));
  } catch (const std::exception&) {
    return -1;
  }
}

// the steps the newest checkpoint holds, 0 without one
std::int64_t checkpoint_steps(const std::string& train) {
  for (const std::string& path : {checkpoint_path(train), previous_checkpoint_path(train)}) {
    if (!fs::exists(path)) continue;
    try {
      return nn::SafetensorsFile(path).i64("world.tick", 1)[0];
    } catch (const std::exception&) {
      continue;  // a damaged one: resuming reports it
    }
  }
  return 0;
}

std::vector<ConfigOverride> workers_overrides(int workers) {
  return {{"run.workers", std::to_string(workers), "experiment: workers"},
          {"run.executor", workers > 1 ? "tbb" : "serial", "experiment: workers"}};
}

}  // namespace

std::string ohprl_executable() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) throw RuntimeError("cannot find the ohprl executable: " + error.message());
  return self.string();
}

const char* to_string(CellState state) {
  switch (state) {
    case CellState::pending:
      return "pending";
    case CellState::partial:
      return "partial";
    case CellState::failed:
      return "failed";
    case CellState::done:
      return "done";
  }
  return "?";
}

std::string cell_directory(const std::string& out, const ExperimentCell& cell) {
  return out + "/" + cell.id;
}

CellStatus cell_status(const Experiment& experiment, const ExperimentCell& cell,
                       const std::string& out) {
  const std::string dir = cell_directory(out, cell), train = dir + "/train";
  CellStatus status;
  if (fs::exists(dir + "/" + kArchivedMarker)) {  // results without checkpoints: done or not
    const std::int64_t archived = summary_ticks(train + "/summary.json");
    if (archived >= experiment.spec.steps && fs::exists(dir + "/eval/summary.json")) {
      status.steps = archived;
      status.state = CellState::done;
    }  // else pending: nothing to extend, it trains again
    return status;
  }
  const std::int64_t finished = summary_ticks(train + "/summary.json");
  status.steps =
      fs::exists(checkpoint_path(train)) && finished >= 0 ? finished : checkpoint_steps(train);
  const std::string evaluated = dir + "/eval/summary.json";
  std::error_code error;
  const bool fresh =
      fs::exists(evaluated) && fs::exists(checkpoint_path(train)) &&
      fs::last_write_time(evaluated, error) >= fs::last_write_time(checkpoint_path(train), error);
  if (status.steps >= experiment.spec.steps && fresh) {
    status.state = CellState::done;
    return status;
  }
  if (fs::exists(dir + "/cell.exit")) {
    std::istringstream code(read_text(dir + "/cell.exit"));
    code >> status.exit_code;
    if (status.exit_code != 0 && status.exit_code != 130) {
      status.state = CellState::failed;
      return status;
    }
  }
  status.state = status.steps > 0 ? CellState::partial : CellState::pending;
  return status;
}

int run_cell(const Experiment& experiment, const ExperimentCell& cell, const std::string& out,
             int workers) {
  const ExperimentSpec& spec = experiment.spec;
  const std::string dir = cell_directory(out, cell), train_dir = dir + "/train";
  const CellStatus status = cell_status(experiment, cell, out);
  if (status.state == CellState::done) {
    std::cout << cell.id << ": done (" << status.steps << " steps, evaluated)\n";
    return kExitOk;
  }
  fs::create_directories(dir);
  if (status.steps < spec.steps) {
    TrainRequest request;
    request.demonstrations = spec.demos;
    if (has_run_checkpoint(train_dir) && fs::exists(train_dir + "/pipeline.yaml")) {
      request.resume = train_dir;  // killed, stopped, or shorter than asked: continue
      request.pipeline.overrides = workers_overrides(workers);
    } else {
      fs::remove_all(train_dir);  // a start that left no checkpoint, or archived: start again
      fs::remove(dir + "/" + kArchivedMarker);
      request.out = train_dir;
      request.pipeline.file = cell.pipeline;
      request.pipeline.overrides = cell.overrides;
      request.pipeline.overrides.push_back({"method", cell.method, "experiment: method"});
      request.pipeline.overrides.push_back(
          {"run.seed", std::to_string(cell.seed), "experiment: seed"});
      for (const ConfigOverride& o : workers_overrides(workers)) {
        request.pipeline.overrides.push_back(o);
      }
    }
    request.pipeline.overrides.push_back(
        {"run.ticks", std::to_string(spec.steps), "experiment: steps"});
    const int trained = train(request);
    if (trained != kExitOk) return trained;
  }
  fs::remove_all(dir + "/eval");
  EvalRequest evaluation;
  evaluation.checkpoint = checkpoint_path(train_dir);
  evaluation.episodes = spec.eval_episodes;
  evaluation.seed = static_cast<std::uint64_t>(spec.eval_seed);
  evaluation.out = dir + "/eval";
  return evaluate(evaluation);
}

}  // namespace ohprl::sessions

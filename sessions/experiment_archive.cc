#include "sessions/experiment_archive.h"

#include <filesystem>

#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "sessions/experiment_cell.h"

namespace ohprl::sessions {

namespace fs = std::filesystem;

namespace {

void copy_into(const fs::path& from, const fs::path& to) {
  fs::create_directories(to.parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

}  // namespace

int archive_experiment(const std::string& out, const std::string& dest) {
  const std::string resolved = out + "/experiment.yaml";
  if (!fs::exists(resolved)) throw UsageError(out + " holds no experiment.yaml: not a run's --out");
  if (fs::weakly_canonical(out) == fs::weakly_canonical(dest)) {
    throw UsageError("experiment archive: DEST is DIR itself");
  }
  const Experiment experiment = load_experiment(resolved);
  fs::create_directories(dest);
  copy_into(resolved, fs::path(dest) / "experiment.yaml");
  for (const fs::directory_entry& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    const bool collected = name == "results.csv" || name == "table.md" ||
                           (name.rfind("curves_", 0) == 0 && e.path().extension() == ".png");
    if (e.is_regular_file() && collected) copy_into(e.path(), fs::path(dest) / name);
  }
  int copied = 0;
  for (const ExperimentCell& cell : experiment.cells) {
    if (cell_status(experiment, cell, out).state != CellState::done) continue;
    const fs::path from = cell_directory(out, cell), to = cell_directory(dest, cell);
    fs::remove_all(to);
    for (const char* file : {"train/summary.json", "train/metrics.csv", "train/learner.csv",
                             "train/pipeline.yaml", "eval/summary.json", "eval/pipeline.yaml"}) {
      if (fs::exists(from / file)) copy_into(from / file, to / file);
    }
    write_file_atomically((to / kArchivedMarker).string(),
                          "results kept by `ohprl experiment archive`; checkpoints not\n");
    ++copied;
  }
  return copied;
}

}  // namespace ohprl::sessions

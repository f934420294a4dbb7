// One cell of an experiment, in <out>/<cell id>/: train/ (the run directory: checkpoints,
// metrics, plots), eval/ (the evaluation's outputs) and cell.log (what the backend captured).
// Running a cell continues what is there: a finished cell is left alone, a killed training
// resumes from its newest checkpoint, a training shorter than the experiment's steps is
// extended (and its evaluation redone). Both backends run it as
// `ohprl experiment cell DIR/experiment.yaml --out DIR --cell ID`.
#pragma once

#include <cstdint>
#include <string>

#include "sessions/experiment.h"

namespace ohprl::sessions {

enum class CellState {
  pending,  // nothing there yet
  partial,  // a checkpoint short of the experiment's steps, or trained but not evaluated
  failed,   // the last attempt exited with an error (cell.exit holds its code)
  done,     // trained to the experiment's steps and evaluated
};
[[nodiscard]] const char* to_string(CellState state);

struct CellStatus {
  CellState state = CellState::pending;
  std::int64_t steps = 0;  // training steps its newest checkpoint holds (0: none)
  int exit_code = 0;       // of the last attempt, when it failed
};

[[nodiscard]] std::string cell_directory(const std::string& out, const ExperimentCell& cell);
[[nodiscard]] CellStatus cell_status(const Experiment& experiment, const ExperimentCell& cell,
                                     const std::string& out);

/// The running ohprl executable's path: what both backends start the cells with.
[[nodiscard]] std::string ohprl_executable();

/// Trains (or resumes, or extends) and evaluates the cell with `workers` threads; returns the
/// exit code (130 when stopped by Ctrl-C or SIGTERM, its checkpoint written).
int run_cell(const Experiment& experiment, const ExperimentCell& cell, const std::string& out,
             int workers);

}  // namespace ohprl::sessions

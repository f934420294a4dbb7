#include "sessions/experiment_slurm.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "sessions/experiment_cell.h"

namespace ohprl::sessions {
namespace {

namespace fs = std::filesystem;

struct ProgramResult {
  int code = -1;  // -1: it could not be started or did not exit normally
  std::string out, err;
};

std::string read_all(int fd) {
  std::string text;
  char buffer[4096];
  ssize_t n;
  while ((n = ::read(fd, buffer, sizeof buffer)) > 0)
    text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

// runs `args` (no shell: nothing to quote), capturing stdout and stderr apart (both are short:
// sbatch's and squeue's answers)
ProgramResult run_program(std::vector<std::string> args) {
  int out_fds[2], err_fds[2];
  if (::pipe(out_fds) != 0) return {};
  if (::pipe(err_fds) != 0) {
    ::close(out_fds[0]);
    ::close(out_fds[1]);
    return {};
  }
  const pid_t child = ::fork();
  if (child < 0) {
    for (int fd : {out_fds[0], out_fds[1], err_fds[0], err_fds[1]}) ::close(fd);
    return {};
  }
  if (child == 0) {
    ::dup2(out_fds[1], STDOUT_FILENO);
    ::dup2(err_fds[1], STDERR_FILENO);
    for (int fd : {out_fds[0], out_fds[1], err_fds[0], err_fds[1]}) ::close(fd);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(out_fds[1]);
  ::close(err_fds[1]);
  ProgramResult result;
  result.out = read_all(out_fds[0]);
  result.err = read_all(err_fds[0]);
  ::close(out_fds[0]);
  ::close(err_fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

// a word for the shell, whatever it holds
std::string quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string newest_job(const std::string& out) {
  std::ifstream in(out + "/slurm/jobs");
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

// the states of the job's array tasks still in the queue: none when Slurm has forgotten the
// job; a RuntimeError when squeue cannot say (a controller down, squeue missing), since a guess
// of "not queued" would let the same cells run twice
std::map<std::string, int> queued_states(const std::string& job) {
  std::map<std::string, int> states;
  if (job.empty()) return states;
  const ProgramResult r = run_program({"squeue", "-h", "-r", "-j", job, "-o", "%T"});
  if (r.code != 0) {
    if (r.err.find("Invalid job id") != std::string::npos) return states;
    throw RuntimeError("cannot tell whether slurm job " + job + " is still queued: squeue " +
                       (r.code == 127 ? std::string("not found") : "failed: " + trimmed(r.err)));
  }
  std::istringstream lines(r.out);
  std::string state;
  while (lines >> state) ++states[state];
  return states;
}

}  // namespace

std::vector<std::string> sbatch_path_options(const SlurmRunRequest& request,
                                             const std::string& name) {
  std::string escaped;  // sbatch expands % in --output: a literal one is %%
  for (char c : request.out) escaped += c == '%' ? std::string("%%") : std::string(1, c);
  return {"--job-name=" + name, "--chdir=" + request.out,
          "--output=" + escaped + "/slurm/%A_%a.out"};
}

namespace {

// the same, as a shell would need them, for the script's comment
std::string sbatch_path_arguments(const SlurmRunRequest& request, const std::string& name) {
  std::string text;
  for (const std::string& option : sbatch_path_options(request, name)) {
    text += (text.empty() ? "" : " ") + quoted(option);
  }
  return text;
}

}  // namespace

std::string sbatch_script(const SlurmRunRequest& request, const std::string& name,
                          std::size_t cells) {
  const std::string out = quoted(request.out);
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by `ohprl experiment run --backend slurm`: one array task per line of\n"
    << "# slurm/cells.txt, each running the cell as the local backend does. Resubmit with\n"
    << "# `sbatch` on this file after editing cells.txt, or run the experiment again.\n"
    << "# The paths are sbatch's arguments, not #SBATCH lines (those split at spaces):\n"
    << "#   sbatch " << sbatch_path_arguments(request, name) << " <this file>\n"
    << "#SBATCH --array=0-" << (cells - 1) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << request.cpus << "\n";
  if (!request.partition.empty()) s << "#SBATCH --partition=" << request.partition << "\n";
  if (!request.time.empty()) s << "#SBATCH --time=" << request.time << "\n";
  s << "set -u\n"
    << "cell=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << out << "/slurm/cells.txt)\n"
    << "[ -n \"$cell\" ] || { echo \"no cell for array task $SLURM_ARRAY_TASK_ID\" >&2; exit 2; "
       "}\n"
    << "dir=" << out << "/\"$cell\"\n"
    << "mkdir -p \"$dir\" && rm -f \"$dir/cell.exit\"\n"
    << "echo \"== slurm job ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID} on $(hostname), "
       "$(date -Is)\" >> \"$dir/cell.log\"\n"
    // a time limit's SIGTERM reaches the cell too: it writes its checkpoint and exits 130
    << quoted(request.binary) << " experiment cell " << quoted(request.experiment_file) << " --out "
    << out << " --cell \"$cell\" --workers " << request.cpus << " >> \"$dir/cell.log\" 2>&1\n"
    << "code=$?\n"
    << "echo \"$code\" > \"$dir/cell.exit.tmp\" && mv \"$dir/cell.exit.tmp\" \"$dir/cell.exit\"\n"
    << "exit \"$code\"\n";
  return s.str();
}

void refuse_if_queued(const std::string& out) {
  const std::string job = newest_job(out);
  if (!queued_states(job).empty()) {
    throw RuntimeError("slurm job " + job + " of " + out +
                       " is still queued or running (squeue -j " + job +
                       "); wait for it or cancel it (scancel " + job + ") first");
  }
}

SlurmSubmission run_slurm(const Experiment& experiment, const SlurmRunRequest& given) {
  SlurmRunRequest request = given;
  if (request.binary.empty()) request.binary = ohprl_executable();
  if (request.cpus < 1) throw UsageError("--cpus must be at least 1");
  refuse_if_queued(request.out);

  SlurmSubmission submission;
  for (const ExperimentCell& cell : experiment.cells) {
    if (cell_status(experiment, cell, request.out).state != CellState::done) {
      submission.cells.push_back(cell.id);
    }
  }
  if (submission.cells.empty()) return submission;

  const std::string slurm = request.out + "/slurm";
  create_directories(slurm);
  std::string list;
  for (const std::string& id : submission.cells) list += id + "\n";
  write_file_atomically(slurm + "/cells.txt", list);
  const std::string name = "ohprl-" + fs::path(request.out).filename().string();
  submission.script = slurm + "/experiment.sbatch";
  write_file_atomically(submission.script, sbatch_script(request, name, submission.cells.size()));
  if (!request.submit) return submission;

  std::vector<std::string> command = {"sbatch", "--parsable"};
  for (const std::string& option : sbatch_path_options(request, name)) command.push_back(option);
  command.push_back(submission.script);
  const ProgramResult r = run_program(command);
  if (r.code != 0) {
    throw RuntimeError("sbatch " + submission.script + " failed" +
                       (r.code == 127 ? std::string(" (is Slurm installed? sbatch not found)")
                                      : " (exit " + std::to_string(r.code) + ")") +
                       ": " + trimmed(r.err + r.out));
  }
  // --parsable prints "<job id>[;<cluster>]" on its last line
  std::string printed = trimmed(r.out);
  printed = printed.substr(printed.find_last_of('\n') + 1);
  submission.job_id = printed.substr(0, printed.find(';'));
  if (submission.job_id.empty() ||
      submission.job_id.find_first_not_of("0123456789") != std::string::npos) {
    throw RuntimeError("sbatch " + submission.script + " answered '" + trimmed(r.out) +
                       "', not a job id; check squeue before submitting again");
  }
  std::ofstream(slurm + "/jobs", std::ios::app) << submission.job_id << "\n";
  return submission;
}

std::string slurm_queue_summary(const std::string& out) {
  const std::string job = newest_job(out);
  std::map<std::string, int> states;
  try {
    states = queued_states(job);
  } catch (const RuntimeError& e) {
    return e.what();
  }
  if (states.empty()) return "";
  std::string text = "slurm job " + job + ":";
  const char* separator = " ";
  for (const auto& [state, count] : states) {
    std::string lower = state;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    text += separator + std::to_string(count) + " " + lower;
    separator = ", ";
  }
  return text;
}

}  // namespace ohprl::sessions

// ohprl train: demonstrations for D_p (recorded with the task's expert when the run has none),
// then OHP-RL training with the simulated operator; a checkpoint at the end and on Ctrl-C, from
// which --resume continues.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <utility>

#include "apps/ohprl/commands.h"
#include "apps/ohprl/run_outputs.h"
#include "apps/ohprl/training.h"
#include "components/episode.h"
#include "components/learner.h"
#include "components/replay.h"
#include "components/sim.h"
#include "engine/core/atomic_file.h"
#include "engine/pipeline/scalar_format.h"
#include "engine/plot/line_plot.h"
#include "engine/run/training_run.h"
#include "engine/run/stop_signal.h"
#include "engine/schedule/profiler.h"
#include "systems/learn/checkpoint.h"
#include "systems/register_builtin.h"

namespace ohprl::cli {
namespace {

constexpr std::size_t kWindow = 20;  // episodes in the rolling rates
constexpr std::uint64_t kLearnerEvery = 100;  // learner iterations between rows of learner.csv

struct LearnerRow {
  std::uint64_t tick;
  std::int64_t iterations;
  LearnerStats stats;
};

// learner.csv and plots of its losses and gate values, against env steps
void write_learner_outputs(const std::string& directory, const std::vector<LearnerRow>& rows) {
  std::ostringstream csv;
  csv << "tick,iterations,critic_loss,actor_loss,preference_actor_loss,online_gate_loss,"
         "preference_gate_loss,temperature,entropy,beta_online,beta_preference,beta_target\n";
  PlotSeries critic{"critic loss", {}, {}}, actor{"actor loss", {}, {}};
  PlotSeries beta_p{"beta on preference states", {}, {}}, beta_o{"beta on online states", {}, {}};
  PlotSeries target{"preference gate target", {}, {}};
  for (const LearnerRow& r : rows) {
    const LearnerStats& s = r.stats;
    csv << r.tick << ',' << r.iterations << ',' << format_double(s.critic_loss) << ','
        << format_double(s.actor_loss) << ',' << format_double(s.preference_actor_loss) << ','
        << format_double(s.online_gate_loss) << ',' << format_double(s.preference_gate_loss) << ','
        << format_double(s.temperature) << ',' << format_double(s.entropy) << ','
        << format_double(s.beta_online) << ',' << format_double(s.beta_preference) << ','
        << format_double(s.beta_target) << '\n';
    const auto x = static_cast<double>(r.tick);
    critic.x.push_back(x);
    critic.y.push_back(s.critic_loss);
    actor.x.push_back(x);
    actor.y.push_back(s.actor_loss);
    for (const auto& [series, value] : {std::pair{&beta_p, s.beta_preference}, {&beta_o, s.beta_online},
                                  {&target, s.beta_target}}) {
      series->x.push_back(x);
      series->y.push_back(value);
    }
  }
  write_file_atomically(directory + "/learner.csv", csv.str());
  if (rows.empty()) return;
  create_directories(directory + "/plots");
  write_line_plot(directory + "/plots/learner_losses.png", {"Learner losses", "tick", "loss", {}, {}},
                  {critic, actor});
  write_line_plot(directory + "/plots/beta.png", {"Gate beta", "tick", "beta", 0.0, 1.05},
                  {beta_p, beta_o, target});
}

// `wanted` successful expert episodes of the training pipeline's task into `path`
void record_demonstrations(const std::string& file, std::vector<ConfigOverride> overrides,
                           std::size_t wanted, const std::string& path) {
  for (const ConfigOverride& o : demonstration_overrides()) overrides.push_back(o);
  const Pipeline pipeline = load_pipeline(file, builtin_registry(), overrides);
  const learn::DemoCollector collector = collect_demonstrations(pipeline, wanted, 5 * wanted);
  if (collector.kept_episodes() < wanted) {
    throw RuntimeError("the expert succeeded in only " + std::to_string(collector.kept_episodes()) +
                       " of " + std::to_string(collector.kept_episodes() + collector.dropped_episodes()) +
                       " episodes: not enough demonstrations");
  }
  learn::write_demonstrations(path, collector.demonstrations());
  std::cerr << "demonstrations: " << collector.kept_episodes() << " successful episodes ("
            << collector.demonstrations().count() << " transitions) in " << path << "\n";
}

// one line for the terminal: episodes, success and intervention rates over the last kWindow
// episodes, env steps and learner updates per second, time left
std::string progress_line(const World& world, std::uint64_t total, double seconds,
                          std::uint64_t first_step, std::int64_t updates) {
  const auto& records = world.resource<EpisodeLog>().records;
  const std::size_t from = records.size() > kWindow ? records.size() - kWindow : 0;
  double successes = 0, takeovers = 0, steps = 0, true_successes = 0;
  bool classifier = false;
  for (std::size_t i = from; i < records.size(); ++i) {
    successes += records[i].success ? 1 : 0;
    true_successes += records[i].true_success ? 1 : 0;
    classifier = classifier || records[i].classifier_judged;
    takeovers += static_cast<double>(records[i].takeover_steps);
    steps += static_cast<double>(records[i].length);
  }
  const double n = static_cast<double>(records.size() - from);
  const std::uint64_t tick = world.tick();
  const double step_rate = seconds > 0 ? static_cast<double>(tick - first_step) / seconds : 0.0;
  const double update_rate = seconds > 0 ? static_cast<double>(updates) / seconds : 0.0;
  const auto eta = static_cast<long long>(
      step_rate > 0 ? static_cast<double>(total - tick) / step_rate + 0.5 : 0.0);
  // with a reward classifier, the success it reports and (in brackets) the detector's
  char truth[32] = "";
  if (classifier) std::snprintf(truth, sizeof truth, " (true %.0f%%)", n > 0 ? 100.0 * true_successes / n : 0.0);
  char line[288];
  std::snprintf(line, sizeof line,
                "step %llu/%llu  episodes %zu  success %.0f%%%s  interventions %.0f%%  "
                "%.0f steps/s  %.0f updates/s  ETA %lld:%02lld",
                static_cast<unsigned long long>(tick), static_cast<unsigned long long>(total),
                records.size(), n > 0 ? 100.0 * successes / n : 0.0, truth,
                steps > 0 ? 100.0 * takeovers / steps : 0.0, step_rate, update_rate, eta / 60,
                eta % 60);
  return line;
}

int train(const Args& args) {
  install_stop_handlers();
  namespace fs = std::filesystem;
  const auto resume = args.value("resume");
  std::string directory, file;
  std::vector<ConfigOverride> overrides = pipeline_overrides(args);
  if (resume) {
    directory = *resume;
    file = directory + "/pipeline.yaml";
    if (!fs::exists(directory + "/checkpoint.safetensors")) {
      throw UsageError("--resume: no checkpoint.safetensors in '" + directory + "'");
    }
  } else {
    if (args.positional_count() == 0) throw UsageError("name a training pipeline, or --resume DIR");
    file = args.positional(0);
    directory = args.value("out").value_or(default_run_directory(file));
    prepare_run_directory(directory);
    const std::string demos = directory + "/demos.safetensors";
    const auto count = static_cast<std::size_t>(std::stoul(args.value("demos").value_or("20")));
    record_demonstrations(file, overrides, count, demos);
    overrides.push_back({"systems.buffers.params.demonstrations", demos, "ohprl train"});
  }
  const Pipeline pipeline = load_pipeline(file, builtin_registry(), overrides);
  if (!resume) write_file_atomically(directory + "/pipeline.yaml", resolved_pipeline_yaml(pipeline));

  const auto [acting_size, learner_size] = TrainingRun::split_sizes(*pipeline.schedule);
  const int workers = static_cast<int>(pipeline.run.workers);
  Profiler acting_profiler(acting_size, workers), learner_profiler(learner_size, workers);
  TrainingRun run(pipeline, &acting_profiler, &learner_profiler);
  World& world = run.world();
  const std::string checkpoint = directory + "/checkpoint.safetensors";
  if (resume) learn::load_checkpoint(checkpoint, world);
  const auto total = static_cast<std::uint64_t>(pipeline.run.ticks);
  const std::uint64_t first = world.tick();
  RunInfo info;
  info.pipeline = file;
  if (world.has<MujocoScene>()) info.control_dt = world.resource<MujocoScene>().control_dt;
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  std::vector<LearnerRow> learner_rows;  // written on the learner's side only
  const bool learns = world.has<LearnerNetworks>();
  const std::int64_t first_update = learns ? world.resource<LearnerNetworks>().iterations : 0;
  std::atomic<std::int64_t> learner_updates{0};  // since the start of this process
  try {
    run.run(
        total,
        [&] {
          const auto now = std::chrono::steady_clock::now();
          if (now - last > std::chrono::seconds(terminal ? 1 : 30)) {
            last = now;
            const double seconds = std::chrono::duration<double>(now - start).count();
            std::fprintf(stderr, terminal ? "\r%s" : "%s\n",
                         progress_line(world, total, seconds, first, learner_updates.load()).c_str());
          }
          return true;
        },
        [&] {
          if (!learns) return;
          const LearnerNetworks& net = world.resource<LearnerNetworks>();
          learner_updates = net.iterations - first_update;
          if (world.tick(Timeline::learner) % kLearnerEvery == 0) {
            learner_rows.push_back({run.steps_done(), net.iterations, net.stats});
          }
        },
        [](const World& w) {  // the sampler skipped: the buffers are still filling
          if (!w.has<LearnerBatch>()) return false;
          const LearnerBatch& b = w.resource<LearnerBatch>();
          return b.online + b.preference == 0;
        });
  } catch (const std::exception& e) {
    info.failure = e.what();
  }
  if (terminal) std::fprintf(stderr, "\n");
  info.ticks = world.tick();
  info.interrupted = info.failure.empty() && world.tick() < total;
  info.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // what was learned is kept whatever stopped the run
  if (info.failure.empty()) learn::save_checkpoint(checkpoint, world);
  const EpisodeSummary summary = write_episode_outputs(directory, world, info);
  write_profile_outputs(directory, run.acting_schedule(), acting_profiler);
  write_profile_outputs(directory, run.learner_schedule(), learner_profiler, "learner_profile");
  write_learner_outputs(directory, learner_rows);
  std::cout << format_summary(summary, info) << "checkpoint and outputs in " << directory << "/\n";
  if (!info.failure.empty()) {
    std::cerr << "ohprl train: error: " << info.failure << "\n";
    return kExitFailure;
  }
  if (info.interrupted) {
    std::cerr << "ohprl train: stopped at step " << world.tick() << "; --resume " << directory
              << " continues\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace

Command train_command() {
  CommandSpec spec;
  spec.name = "train";
  spec.summary = "OHP-RL training with the simulated operator; checkpoint, metrics, plots";
  spec.optional_positionals = {"PIPELINE"};  // not with --resume
  spec.flags = pipeline_flags();
  spec.flags.push_back({"out", "DIR", "run directory (default runs/<name>-<time>)"});
  spec.flags.push_back({"resume", "DIR", "continue the run in DIR from its checkpoint"});
  spec.flags.push_back({"demos", "N", "successful expert episodes recorded for D_p (default 20)"});
  spec.details =
      "Records --demos successful episodes of the task's expert into DIR/demos.safetensors (they\n"
      "prefill D_p), then trains for run.ticks environment steps: run.training sync runs\n"
      "run.updates_per_step learner iterations after each step (reproducible), async runs the\n"
      "learner on its own thread. DIR receives pipeline.yaml, checkpoint.safetensors, metrics.csv,\n"
      "summary.json, plots/*.png and profile.*. Ctrl-C or SIGTERM stops at the next step and\n"
      "writes the checkpoint; `ohprl train --resume DIR` continues from it.\n"
      "Example: ohprl train pipelines/press_bell.yaml --ticks 20000 --workers 2";
  return {spec, train};
}

}  // namespace ohprl::cli

// What a run leaves in its directory besides the resolved pipeline: episode metrics as CSV,
// a JSON summary, PNG plots, and the per-system profile.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "components/episode.h"
#include "engine/core/world.h"
#include "engine/pipeline/pipeline.h"
#include "engine/schedule/profiler.h"

namespace ohprl::sessions {

struct RunInfo {
  std::string pipeline;
  std::uint64_t ticks = 0;
  bool interrupted = false;
  std::string failure;  // what stopped the run, when a system failed
  double wall_seconds = 0.0;
  std::size_t episode_limit = 0;     // > 0: the episodes that count (see episode_quotas)
  std::optional<double> control_dt;  // s per tick, when the pipeline simulates time
  std::string method;                // the learning rule (`method:`), or empty
  std::string operator_profile;      // the operator profile (`operator:`), or empty
  /// Each learner system's settings as it ran: name, type, its parameters in YAML flow style.
  struct SystemSettings {
    std::string name, type, params;
  };
  std::vector<SystemSettings> method_settings;
};

/// The run's method and its learner systems' parameters (phases sample..publish), for RunInfo.
void describe_method(const Pipeline& pipeline, RunInfo& info);

/// The numbers of a run's episodes.
struct EpisodeSummary {
  std::size_t episodes = 0;
  std::size_t successes = 0;
  double success_rate = 0.0;
  double mean_length = 0.0;                   // steps, all episodes
  std::optional<double> mean_time_s;          // successful episodes, when control_dt is known
  std::map<std::string, std::size_t> events;  // why episodes ended
  // with a reward classifier: the detector's successes and the classifier's mistakes (steps)
  bool classifier_judged = false;
  std::size_t true_successes = 0;
  std::int64_t reward_false_positives = 0, reward_false_negatives = 0;
  // commands with a NaN or an infinity the arbiter replaced by holding still (this process)
  std::int64_t non_finite_commands = 0;
};

/// The records that count toward a quota (engine/run/run_loop.h's episode_quotas): each
/// entity's first quota[e], in the order they finished.
[[nodiscard]] std::vector<EpisodeRecord> counted_records(const std::vector<EpisodeRecord>& records,
                                                         const std::vector<std::size_t>& quotas);

/// `runs/<pipeline stem>-<yyyymmdd-hhmmss>`, made unique with a suffix.
[[nodiscard]] std::string default_run_directory(const std::string& pipeline_path);
/// Creates the directory; refuses one that already holds files (a previous run's outputs).
void prepare_run_directory(const std::string& directory);

/// metrics.csv, summary.json and plots/*.png from the world's EpisodeLog (summary only when the
/// pipeline logs no episodes).
EpisodeSummary write_episode_outputs(const std::string& directory, const World& world,
                                     const RunInfo& info);
/// {"episodes": .., "success_rate": .., "mean_time_s": .., "events": {..}}
[[nodiscard]] std::string episode_summary_json(const EpisodeSummary& summary);
/// One line for the terminal.
[[nodiscard]] std::string format_summary(const EpisodeSummary& summary, const RunInfo& info);
/// <stem>.txt (the table) and <stem>.csv.
void write_profile_outputs(const std::string& directory, const Schedule& schedule,
                           const Profiler& profiler, const std::string& stem = "profile");

}  // namespace ohprl::sessions

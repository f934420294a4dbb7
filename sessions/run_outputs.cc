#include "sessions/run_outputs.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "components/arm.h"
#include "components/episode.h"
#include "components/learner.h"
#include "engine/core/atomic_file.h"
#include "engine/core/text_format.h"
#include "engine/nn/gemm_backend.h"
#include "engine/pipeline/scalar_format.h"
#include "engine/plot/line_plot.h"
#include "engine/run/run_loop.h"
#include "engine/schedule/profile_report.h"
#include "sessions/metrics_file.h"

namespace ohprl::sessions {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kRollingWindow = 20;  // episodes in the rolling success rate

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace

std::vector<EpisodeRecord> counted_records(const std::vector<EpisodeRecord>& records,
                                           const std::vector<std::size_t>& quotas) {
  std::vector<std::size_t> taken(quotas.size(), 0);
  std::vector<EpisodeRecord> out;
  for (const EpisodeRecord& r : records) {
    if (r.entity < quotas.size() && taken[r.entity] < quotas[r.entity]) {
      ++taken[r.entity];
      out.push_back(r);
    }
  }
  return out;
}

std::string default_run_directory(const std::string& pipeline_path) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  const std::string base = "runs/" + fs::path(pipeline_path).stem().string() + "-" + stamp;
  std::string candidate = base;
  for (int i = 2; fs::exists(candidate); ++i) candidate = base + "-" + std::to_string(i);
  return candidate;
}

void prepare_run_directory(const std::string& directory) {
  std::error_code error;
  if (fs::exists(directory, error) && !fs::is_empty(directory, error)) {
    throw UsageError("the output directory '" + directory +
                     "' already holds files; choose another --out (nothing was overwritten)");
  }
  create_directories(directory);
}

EpisodeSummary write_episode_outputs(const std::string& directory, const World& world,
                                     const RunInfo& info) {
  const bool has_log = world.has<EpisodeLog>();
  std::vector<EpisodeRecord> records;
  if (has_log) records = world.resource<EpisodeLog>().records;
  if (info.episode_limit > 0) {
    records = counted_records(records, episode_quotas(info.episode_limit, world.entities()));
  }

  EpisodeSummary summary;
  summary.classifier_judged = std::any_of(
      records.begin(), records.end(), [](const EpisodeRecord& r) { return r.classifier_judged; });
  double length_sum = 0, success_steps = 0, return_sum = 0;
  std::string csv = metrics_header(summary.classifier_judged, !info.method.empty(),
                                   !info.operator_profile.empty());
  for (const EpisodeRecord& r : records) {
    summary.true_successes += r.true_success ? 1 : 0;
    summary.reward_false_positives += r.reward_false_positives;
    summary.reward_false_negatives += r.reward_false_negatives;
    summary.successes += r.success ? 1 : 0;
    length_sum += static_cast<double>(r.length);
    success_steps += r.success ? static_cast<double>(r.length) : 0.0;
    return_sum += r.episode_return;
    ++summary.events[to_string(r.event)];
    csv += metrics_row(r, summary.classifier_judged, info.method, info.operator_profile);
  }
  summary.episodes = records.size();
  if (world.has<ExecutedAction>()) {
    for (const ExecutedAction& a : world.components<ExecutedAction>()) {
      summary.non_finite_commands += a.non_finite_replaced;
    }
  }
  const double n = static_cast<double>(records.size());
  summary.success_rate = records.empty() ? 0.0 : static_cast<double>(summary.successes) / n;
  summary.mean_length = records.empty() ? 0.0 : length_sum / n;
  if (info.control_dt && summary.successes > 0) {
    summary.mean_time_s = *info.control_dt * success_steps / static_cast<double>(summary.successes);
  }
  const double mean_return = records.empty() ? 0.0 : return_sum / n;

  std::ostringstream json;
  std::string settings;
  for (const RunInfo::SystemSettings& s : info.method_settings) {
    settings += std::string(settings.empty() ? "" : ",\n") + "    " + json_quote(s.name) +
                ": {\"type\": " + json_quote(s.type) + ", \"params\": " + json_quote(s.params) +
                "}";
  }
  json << "{\n  \"pipeline\": " << json_quote(info.pipeline) << ",\n"
       << "  \"method\": " << (info.method.empty() ? "null" : json_quote(info.method)) << ",\n"
       << "  \"operator\": "
       << (info.operator_profile.empty() ? "null" : json_quote(info.operator_profile)) << ",\n"
       << "  \"method_settings\": {" << (settings.empty() ? "" : "\n" + settings + "\n  ") << "},\n"
       << "  \"ticks\": " << info.ticks << ",\n"
       << "  \"entities\": " << world.entities() << ",\n"
       << "  \"interrupted\": " << (info.interrupted ? "true" : "false") << ",\n"
       << "  \"failure\": " << (info.failure.empty() ? "null" : json_quote(info.failure)) << ",\n"
       << "  \"wall_s\": " << fixed(info.wall_seconds, 3) << ",\n"
       << "  \"gemm_backend\": " << json_quote(nn::gemm_backend_name(nn::gemm_backend())) << ",\n"
       << "  \"learner_precision\": "
       << (world.has<ActorNetwork>() ? json_quote(world.resource<ActorNetwork>().config.precision)
                                     : std::string("null"))
       << ",\n"
       << "  \"control_dt_s\": "
       << (info.control_dt ? format_double(*info.control_dt) : std::string("null")) << ",\n"
       << "  \"mean_episode_length\": " << format_double(summary.mean_length) << ",\n"
       << "  \"mean_return\": " << format_double(mean_return) << ",\n"
       << "  \"non_finite_commands_replaced\": " << summary.non_finite_commands << ",\n"
       << "  \"summary\": " << episode_summary_json(summary) << "}\n";
  write_file_atomically(directory + "/summary.json", json.str());
  if (!has_log) return summary;
  write_file_atomically(directory + "/metrics.csv", csv);

  // rolling success rate and mean length against the tick each episode ended
  PlotSeries rate{"success rate (last " + std::to_string(kRollingWindow) + " episodes)", {}, {}};
  PlotSeries length{"episode length (mean of last " + std::to_string(kRollingWindow) + ")", {}, {}};
  PlotSeries truth{"success by the detector (last " + std::to_string(kRollingWindow) + ")", {}, {}};
  std::size_t window_successes = 0, window_true = 0;
  double window_length = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    window_successes += records[i].success ? 1 : 0;
    window_true += records[i].true_success ? 1 : 0;
    if (i >= kRollingWindow) window_true -= records[i - kRollingWindow].true_success ? 1 : 0;
    window_length += static_cast<double>(records[i].length);
    if (i >= kRollingWindow) {
      window_successes -= records[i - kRollingWindow].success ? 1 : 0;
      window_length -= static_cast<double>(records[i - kRollingWindow].length);
    }
    const double in_window = static_cast<double>(std::min(i + 1, kRollingWindow));
    rate.x.push_back(static_cast<double>(records[i].end_tick));
    rate.y.push_back(static_cast<double>(window_successes) / in_window);
    truth.x.push_back(rate.x.back());
    truth.y.push_back(static_cast<double>(window_true) / in_window);
    length.x.push_back(static_cast<double>(records[i].end_tick));
    length.y.push_back(window_length / in_window);
  }
  create_directories(directory + "/plots");
  PlotSpec rate_spec{"Success rate", "tick", "success rate", 0.0, 1.05};
  if (summary.classifier_judged)
    rate.label = "success by the reward classifier (last " + std::to_string(kRollingWindow) + ")";
  write_line_plot(directory + "/plots/success_rate.png", rate_spec,
                  summary.classifier_judged ? std::vector<PlotSeries>{rate, truth}
                                            : std::vector<PlotSeries>{rate});
  PlotSpec length_spec{"Episode length", "tick", "steps", 0.0, std::nullopt};
  write_line_plot(directory + "/plots/episode_length.png", length_spec, {length});
  // the operator's share of each episode's steps, as an exponential moving average (the paper's
  // intervention rate); drawn when any episode had a takeover
  const bool any_takeover = std::any_of(
      records.begin(), records.end(), [](const EpisodeRecord& r) { return r.takeover_steps > 0; });
  if (any_takeover) {
    PlotSeries rate_of{"intervention rate (EMA, 0.1 per episode)", {}, {}};
    double ema = 0.0;
    for (std::size_t i = 0; i < records.size(); ++i) {
      const double share = records[i].length > 0 ? static_cast<double>(records[i].takeover_steps) /
                                                       static_cast<double>(records[i].length)
                                                 : 0.0;
      ema = i == 0 ? share : 0.9 * ema + 0.1 * share;
      rate_of.x.push_back(static_cast<double>(records[i].end_tick));
      rate_of.y.push_back(ema);
    }
    PlotSpec spec{"Intervention rate", "tick", "share of steps", 0.0, 1.05};
    write_line_plot(directory + "/plots/intervention_rate.png", spec, {rate_of});
  }
  return summary;
}

std::string episode_summary_json(const EpisodeSummary& summary) {
  std::string out =
      "{\"episodes\": " + std::to_string(summary.episodes) +
      ", \"success_rate\": " + format_double(summary.success_rate) +
      ", \"mean_time_s\": " + (summary.mean_time_s ? format_double(*summary.mean_time_s) : "null") +
      ", \"events\": {";
  bool first = true;
  for (const auto& [event, count] : summary.events) {
    out += (first ? "" : ", ") + json_quote(event) + ": " + std::to_string(count);
    first = false;
  }
  out += "}";
  if (summary.classifier_judged) {
    out +=
        ", \"reward_classifier\": {\"true_successes\": " + std::to_string(summary.true_successes) +
        ", \"true_success_rate\": " +
        format_double(summary.episodes == 0 ? 0.0
                                            : static_cast<double>(summary.true_successes) /
                                                  static_cast<double>(summary.episodes)) +
        ", \"false_positive_steps\": " + std::to_string(summary.reward_false_positives) +
        ", \"false_negative_steps\": " + std::to_string(summary.reward_false_negatives) + "}";
  }
  return out + "}";
}

std::string format_summary(const EpisodeSummary& summary, const RunInfo& info) {
  std::string out = std::to_string(info.ticks) + " ticks in " + fixed(info.wall_seconds, 2) + " s";
  if (summary.episodes == 0) return out + "\n";
  out += "; " + std::to_string(summary.episodes) + " episodes, success rate " +
         fixed(100.0 * summary.success_rate, 1) + "%";
  if (summary.mean_time_s) {
    out += ", mean execution time " + fixed(*summary.mean_time_s, 2) + " s (successful episodes)";
  } else {
    out += ", mean length " + fixed(summary.mean_length, 1) + " steps";
  }
  std::string events;
  for (const auto& [event, count] : summary.events) {
    if (event == "success") continue;
    events += (events.empty() ? "" : ", ") + event + " " + std::to_string(count);
  }
  out += events.empty() ? "" : "; ended otherwise: " + events;
  if (summary.classifier_judged) {
    out += "\nreward classifier: " + std::to_string(summary.true_successes) +
           " episodes succeeded by the detector; " +
           std::to_string(summary.reward_false_positives) + " false positive and " +
           std::to_string(summary.reward_false_negatives) + " false negative steps";
  }
  if (summary.non_finite_commands > 0) {
    out += "\nwarning: " + std::to_string(summary.non_finite_commands) +
           " commands held a NaN or an infinity; the arm held still instead (a diverged policy?)";
  }
  return out + "\n";
}

void write_profile_outputs(const std::string& directory, const Schedule& schedule,
                           const Profiler& profiler, const std::string& stem) {
  write_file_atomically(directory + "/" + stem + ".txt", format_profile_table(schedule, profiler));
  write_file_atomically(directory + "/" + stem + ".csv", profile_csv(schedule, profiler));
}

void describe_method(const Pipeline& pipeline, RunInfo& info) {
  info.method = pipeline.method;
  info.operator_profile = pipeline.operator_profile;
  info.method_settings.clear();
  for (const Pipeline::DeclaredSystem& declared : pipeline.declared) {
    const std::size_t i = pipeline.schedule->find(declared.name);
    if (i == pipeline.schedule->size()) continue;
    const SystemEntry& entry = pipeline.schedule->entry(i);
    if (entry.declaration.phase < Phase::sample) continue;
    YAML::Emitter out;
    out << YAML::Flow << YAML::BeginMap;
    declared.params->write(out);
    out << YAML::EndMap;
    info.method_settings.push_back({entry.name, entry.type, out.c_str()});
  }
}

}  // namespace ohprl::sessions

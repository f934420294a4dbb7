#include "sessions/metrics_file.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "components/operator.h"
#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "engine/pipeline/scalar_format.h"

namespace ohprl::sessions {

std::string metrics_header(bool judged, bool with_method, bool with_operator) {
  std::string out =
      "end_tick,entity,episode,length,return,success,event,takeover_steps,takeover_segments,"
      "takeovers_unsafe,takeovers_imminent,takeovers_stall";
  // the segments by the kind of correction they gave
  for (int k = 0; k < kTakeoverKinds; ++k) {
    out += std::string(",takeovers_") + takeover_kind_name(static_cast<TakeoverKind>(k));
  }
  // a reward classifier's episodes: `success` is its verdict, true_success the detector's
  if (judged) out += ",true_success,reward_false_positives,reward_false_negatives";
  if (with_method) out += ",method";
  if (with_operator) out += ",operator";
  return out + '\n';
}

std::string metrics_row(const EpisodeRecord& r, bool judged, const std::string& method,
                        const std::string& operator_profile) {
  std::string out = std::to_string(r.end_tick) + ',' + std::to_string(r.entity) + ',' +
                    std::to_string(r.episode) + ',' + std::to_string(r.length) + ',' +
                    format_double(r.episode_return) + ',' + (r.success ? "1" : "0") + ',' +
                    to_string(r.event) + ',' + std::to_string(r.takeover_steps) + ',' +
                    std::to_string(r.takeover_segments) + ',' + std::to_string(r.takeovers_unsafe) +
                    ',' + std::to_string(r.takeovers_imminent) + ',' +
                    std::to_string(r.takeovers_stall);
  for (const std::int64_t n : r.takeovers_by_kind) out += ',' + std::to_string(n);
  if (judged) {
    out += std::string(",") + (r.true_success ? "1" : "0") + ',' +
           std::to_string(r.reward_false_positives) + ',' +
           std::to_string(r.reward_false_negatives);
  }
  if (!method.empty()) out += ',' + method;
  if (!operator_profile.empty()) out += ',' + operator_profile;
  return out + '\n';
}

std::vector<MetricsRow> read_metrics_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<MetricsRow> out;
  if (!std::getline(in, line)) return out;
  std::vector<std::string> header;
  for (std::istringstream cells(line); std::getline(cells, line, ',');) header.push_back(line);
  const auto column = [&](const char* name) {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end()) {
      throw RuntimeError(path + ":1: no column '" + name + "' (not an ohprl metrics.csv?)");
    }
    return static_cast<std::size_t>(at - header.begin());
  };
  const std::size_t end = column("end_tick"), length = column("length"),
                    success = column("success"), takeover = column("takeover_steps");
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<std::string> cells;
    for (std::istringstream row(line); std::getline(row, line, ',');) cells.push_back(line);
    if (cells.size() < header.size()) continue;  // the last row, cut short by a kill
    const auto count = [&](std::size_t c) {
      const std::optional<std::int64_t> v = parse_int64(cells[c]);
      if (!v || *v < 0) {
        throw RuntimeError(path + ":" + std::to_string(number) + ": " + header[c] + " '" +
                           cells[c] + "' is not a count");
      }
      return *v;
    };
    out.push_back({count(end), count(length), count(success), count(takeover)});
  }
  return out;
}

MetricsAppender::MetricsAppender(std::string path, std::string method, std::string operator_profile)
    : path_(std::move(path)), method_(std::move(method)), operator_(std::move(operator_profile)) {}

MetricsAppender::~MetricsAppender() {
  if (file_ != nullptr) std::fclose(file_);
}

void MetricsAppender::rewrite(const std::vector<EpisodeRecord>& records) {
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  written_ = records.size();
  if (records.empty()) {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
    return;
  }
  judged_ = records.front().classifier_judged;
  std::string content = metrics_header(judged_, !method_.empty(), !operator_.empty());
  for (const EpisodeRecord& r : records) content += metrics_row(r, judged_, method_, operator_);
  write_file_atomically(path_, content);
}

void MetricsAppender::open_for_append() {
  file_ = std::fopen(path_.c_str(), "a");
  if (file_ == nullptr) {
    throw RuntimeError("cannot append to '" + path_ + "': " + std::strerror(errno));
  }
}

void MetricsAppender::append_new(const std::vector<EpisodeRecord>& records) {
  if (records.size() <= written_) return;
  std::string rows;
  if (written_ == 0) {  // the first episode fixes the columns
    judged_ = records.front().classifier_judged;
    rows = metrics_header(judged_, !method_.empty(), !operator_.empty());
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  for (std::size_t i = written_; i < records.size(); ++i) {
    rows += metrics_row(records[i], judged_, method_, operator_);
  }
  if (file_ == nullptr) open_for_append();
  if (std::fwrite(rows.data(), 1, rows.size(), file_) != rows.size() || std::fflush(file_) != 0) {
    throw RuntimeError("cannot append to '" + path_ + "': " + std::strerror(errno));
  }
  written_ = records.size();
}

void MetricsAppender::sync() {
  if (file_ != nullptr && ::fsync(::fileno(file_)) != 0) {
    throw RuntimeError("cannot flush '" + path_ + "': " + std::strerror(errno));
  }
}

}  // namespace ohprl::sessions

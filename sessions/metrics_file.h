// metrics.csv, one row per finished episode. A training run appends each episode's row as it
// ends and flushes it, so a crash keeps every finished episode; a resumed run rewrites the file
// with its checkpoint's episodes first, so no row repeats. The end of a run writes it whole
// (run_outputs.h), from the same header and rows.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "components/episode.h"

namespace ohprl::sessions {

/// The header line. `judged`: a reward classifier judged the episodes (its three columns);
/// `with_method`, `with_operator`: the method's and the operator profile's columns.
[[nodiscard]] std::string metrics_header(bool judged, bool with_method, bool with_operator = false);
/// One row, with the method's and the operator profile's columns when they are not empty.
[[nodiscard]] std::string metrics_row(const EpisodeRecord& r, bool judged,
                                      const std::string& method,
                                      const std::string& operator_profile = "");

/// The columns other commands read back from a metrics.csv (experiment results and curves).
struct MetricsRow {
  std::int64_t end_tick = 0, length = 0, success = 0, takeover_steps = 0;
};

/// Reads a metrics.csv; a missing file gives no rows, a row a kill cut short is skipped. A
/// missing column or a cell that is not a count is a RuntimeError naming the file and line.
[[nodiscard]] std::vector<MetricsRow> read_metrics_rows(const std::string& path);

class MetricsAppender {
 public:
  MetricsAppender(std::string path, std::string method, std::string operator_profile = "");
  ~MetricsAppender();
  MetricsAppender(const MetricsAppender&) = delete;
  MetricsAppender& operator=(const MetricsAppender&) = delete;

  /// The file anew, atomically, with these records (none: no file until the first one ends).
  void rewrite(const std::vector<EpisodeRecord>& records);
  /// Appends the records after those already written and flushes them to the system.
  void append_new(const std::vector<EpisodeRecord>& records);
  /// Flushes what was appended to the disk (at a checkpoint).
  void sync();

 private:
  void open_for_append();
  std::string path_, method_, operator_;
  std::size_t written_ = 0;  // records in the file
  bool judged_ = false;      // the header's columns, fixed by the first record
  std::FILE* file_ = nullptr;
};

}  // namespace ohprl::sessions

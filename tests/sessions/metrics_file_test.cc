// metrics.csv's rows line up with its header, cell for cell, and carry what the episode log
// recorded (the takeovers by cause included): what experiment results and plots read back.
#include "sessions/metrics_file.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace ohprl::sessions {
namespace {

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line.substr(0, line.find('\n')));
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

TEST(MetricsFile, EveryRowHasAValueUnderEachOfTheHeadersColumns) {
  EpisodeRecord r{120, 1, 7, 60, 1.0, true, TaskEvent::success, 12, 4};
  r.takeovers_unsafe = 1;
  r.takeovers_imminent = 0;
  r.takeovers_stall = 2;
  r.classifier_judged = true;
  r.true_success = false;
  r.reward_false_positives = 3;
  r.takeovers_by_kind = {1, 2, 0, 0, 1};
  for (bool judged : {false, true}) {
    const std::vector<std::string> header = cells(metrics_header(judged, true, true));
    const std::vector<std::string> row = cells(metrics_row(r, judged, "ohp_rl", "realistic"));
    ASSERT_EQ(header.size(), row.size()) << judged;
    auto value = [&](const std::string& column) {
      for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] == column) return row[i];
      }
      ADD_FAILURE() << "no column " << column;
      return std::string();
    };
    EXPECT_EQ(value("takeover_steps"), "12");
    EXPECT_EQ(value("takeover_segments"), "4");
    EXPECT_EQ(value("takeovers_unsafe"), "1");
    EXPECT_EQ(value("takeovers_imminent"), "0");
    EXPECT_EQ(value("takeovers_stall"), "2");
    EXPECT_EQ(value("event"), "success");
    EXPECT_EQ(value("method"), "ohp_rl");
    EXPECT_EQ(value("operator"), "realistic");
    EXPECT_EQ(value("takeovers_clean"), "1");
    EXPECT_EQ(value("takeovers_wrong"), "2");
    EXPECT_EQ(value("takeovers_unneeded"), "0");
    EXPECT_EQ(value("takeovers_novice"), "0");
    EXPECT_EQ(value("takeovers_late"), "1");
    if (judged) {
      EXPECT_EQ(value("reward_false_positives"), "3");
    }
  }
}

}  // namespace
}  // namespace ohprl::sessions

#include "engine/schedule/profile_report.h"

#include "engine/core/text_format.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <sstream>

namespace ohprl {
namespace {

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

std::string us(double ns) {
  return format("%.2f", ns / 1e3);
}

std::string workers_column(const RunStats& stats) {
  std::string out;
  for (std::size_t w = 0; w < stats.runs_per_worker.size(); ++w) {
    if (stats.runs_per_worker[w] == 0) continue;
    if (!out.empty()) out += ' ';
    out += "w" + std::to_string(w) + ":" + std::to_string(stats.runs_per_worker[w]);
  }
  return out.empty() ? "-" : out;
}

std::string pad(const std::string& text, std::size_t width, bool right) {
  if (text.size() >= width) return text;
  const std::string fill(width - text.size(), ' ');
  return right ? fill + text : text + fill;
}

std::vector<std::size_t> by_total_time(const Profiler& profiler) {
  std::vector<std::size_t> order(profiler.systems());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return profiler.system(a).total_ns > profiler.system(b).total_ns;
  });
  return order;
}

}  // namespace

std::string format_profile_table(const Schedule& schedule, const Profiler& profiler) {
  std::uint64_t all_systems_ns = 0;
  for (std::size_t i = 0; i < profiler.systems(); ++i)
    all_systems_ns += profiler.system(i).total_ns;

  const std::vector<std::string> header = {"system",   "type",   "phase",          "runs",
                                           "total ms", "share",  "mean us",        "p50 us",
                                           "p99 us",   "max us", "runs per worker"};
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i : by_total_time(profiler)) {
    const RunStats& s = profiler.system(i);
    const SystemEntry& e = schedule.entry(i);
    const double share = all_systems_ns == 0 ? 0.0
                                             : 100.0 * static_cast<double>(s.total_ns) /
                                                   static_cast<double>(all_systems_ns);
    rows.push_back({e.name, e.type, to_string(e.declaration.phase), std::to_string(s.count),
                    format("%.3f", static_cast<double>(s.total_ns) / 1e6), format("%.1f%%", share),
                    us(s.mean_ns()), us(s.quantile_ns(0.5)), us(s.quantile_ns(0.99)),
                    us(static_cast<double>(s.max_ns)), workers_column(s)});
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& row : rows) width[c] = std::max(width[c], row[c].size());
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const bool numeric = c >= 3 && c + 1 < cells.size();
      out += pad(cells[c], width[c], numeric) + (c + 1 < cells.size() ? "  " : "");
    }
    return out + "\n";
  };
  std::string out = line(header);
  for (const auto& row : rows) out += line(row);

  const RunStats& t = profiler.ticks();
  out += "\n";
  out += "ticks: " + std::to_string(t.count) + ", wall per tick: mean " + us(t.mean_ns()) +
         " us, p50 " + us(t.quantile_ns(0.5)) + " us, p99 " + us(t.quantile_ns(0.99)) +
         " us, max " + us(static_cast<double>(t.max_ns)) + " us\n";
  if (t.total_ns > 0) {
    const double parallelism =
        static_cast<double>(all_systems_ns) / static_cast<double>(t.total_ns);
    out += "system time / wall time: " + format("%.2f", parallelism) + " on " +
           std::to_string(profiler.workers()) + " worker(s); time outside systems: " +
           format("%.1f%%", std::max(0.0, 100.0 * (1.0 - std::min(parallelism, 1.0)))) +
           " of wall (scheduling, idle workers)\n";
  }
  // the pairs that did run side by side on different workers, most often first
  std::vector<std::pair<std::uint64_t, std::pair<std::size_t, std::size_t>>> pairs;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    for (std::size_t j = i + 1; j < schedule.size(); ++j) {
      if (profiler.side_by_side(i, j) > 0) pairs.push_back({profiler.side_by_side(i, j), {i, j}});
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  if (!pairs.empty()) {
    out += "side by side on different workers (ticks in which the two runs overlapped):\n";
    for (std::size_t k = 0; k < pairs.size() && k < 8; ++k) {
      const auto [i, j] = pairs[k].second;
      out += "  " + schedule.entry(i).name + " | " + schedule.entry(j).name + ": " +
             std::to_string(pairs[k].first) + " of " + std::to_string(t.count) + " ticks\n";
    }
  }
  return out;
}

std::string profile_csv(const Schedule& schedule, const Profiler& profiler) {
  std::ostringstream out;
  out << "system,type,phase,runs,total_us,mean_us,p50_us,p99_us,max_us";
  for (int w = 0; w < profiler.workers(); ++w) out << ",runs_worker" << w;
  out << "\n";
  for (std::size_t i : by_total_time(profiler)) {
    const RunStats& s = profiler.system(i);
    const SystemEntry& e = schedule.entry(i);
    out << csv_field(e.name) << ',' << csv_field(e.type) << ',' << to_string(e.declaration.phase)
        << ',' << s.count << ',' << us(static_cast<double>(s.total_ns)) << ',' << us(s.mean_ns())
        << ',' << us(s.quantile_ns(0.5)) << ',' << us(s.quantile_ns(0.99)) << ','
        << us(static_cast<double>(s.max_ns));
    for (std::uint64_t runs : s.runs_per_worker) out << ',' << runs;
    out << "\n";
  }
  return out.str();
}

std::string chrome_trace_json(const Schedule& schedule, const TraceRecorder& trace, int workers,
                              const std::string& process_name) {
  std::vector<TraceEvent> events = trace.events();
  std::uint64_t origin = ~std::uint64_t{0};
  for (const TraceEvent& e : events) origin = std::min(origin, e.start_ns);

  std::string out = "{\"displayTimeUnit\":\"ms\",\"traceEvents\":[\n";
  out += "{\"name\":\"process_name\",\"ph\":\"M\",\"pid\":1,\"tid\":0,\"args\":{\"name\":" +
         json_quote(process_name) + "}}";
  for (int w = 0; w < workers; ++w) {
    out += ",\n{\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":1,\"tid\":" + std::to_string(w) +
           ",\"args\":{\"name\":\"worker " + std::to_string(w) + "\"}}";
  }
  for (const TraceEvent& e : events) {
    const SystemEntry& entry = schedule.entry(e.system);
    out += ",\n{\"name\":" + json_quote(entry.name) + ",\"cat\":\"" +
           to_string(entry.declaration.phase) +
           "\",\"ph\":\"X\",\"pid\":1,\"tid\":" + std::to_string(e.worker) +
           ",\"ts\":" + format("%.3f", static_cast<double>(e.start_ns - origin) / 1e3) +
           ",\"dur\":" + format("%.3f", static_cast<double>(e.end_ns - e.start_ns) / 1e3) +
           ",\"args\":{\"tick\":" + std::to_string(e.tick) + ",\"type\":" + json_quote(entry.type) +
           "}}";
  }
  out += "\n]}\n";
  return out;
}

}  // namespace ohprl

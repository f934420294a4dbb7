// Building schedules of synthetic systems in tests.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/schedule/schedule.h"
#include "engine/testing/synthetic_systems.h"

namespace ohprl::testing {

struct SystemSpec {
  std::string name;
  Phase phase = Phase::decide;
  std::vector<std::string> reads;
  std::vector<std::string> writes;
  bool exclusive = false;
  std::uint32_t period = 1;
  std::vector<std::string> after;
  std::vector<std::string> before;
};

inline SystemSpec sys(std::string name, Phase phase, std::vector<std::string> reads,
                      std::vector<std::string> writes, bool exclusive = false) {
  SystemSpec s;
  s.name = std::move(name);
  s.phase = phase;
  s.reads = std::move(reads);
  s.writes = std::move(writes);
  s.exclusive = exclusive;
  return s;
}

inline SystemEntry synthetic_entry(const SystemSpec& spec, std::int64_t spin_ns = 0) {
  SyntheticSystem::Params params;
  params.reads = spec.reads;
  params.writes = spec.writes;
  params.spin_ns = spin_ns;
  SystemEntry entry;
  entry.name = spec.name;
  entry.type = "synthetic";
  entry.system = std::make_shared<SyntheticSystem>(params);
  entry.system->declare(entry.declaration);
  entry.declaration.phase = spec.phase;
  entry.declaration.exclusive = spec.exclusive;
  entry.declaration.period = spec.period;
  entry.mark = {"test", 1, 1};
  for (const std::string& a : spec.after) entry.after.push_back({a, {"test", 2, 3}});
  for (const std::string& b : spec.before) entry.before.push_back({b, {"test", 4, 5}});
  return entry;
}

inline Schedule make_schedule(const std::vector<SystemSpec>& specs) {
  std::vector<SystemEntry> entries;
  for (const SystemSpec& s : specs) entries.push_back(synthetic_entry(s));
  return Schedule(std::move(entries));
}

inline std::vector<std::string> order_of(const Schedule& schedule) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < schedule.size(); ++i) names.push_back(schedule.entry(i).name);
  return names;
}

}  // namespace ohprl::testing

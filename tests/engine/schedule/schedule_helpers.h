// Building schedules of synthetic systems in tests.
#pragma once

#include <algorithm>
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
  // distinct marks, so a test can tell which constraint an error blames
  for (std::size_t k = 0; k < spec.after.size(); ++k) {
    entry.after.push_back({spec.after[k], {spec.name, 10 + static_cast<int>(k), 3}});
  }
  for (std::size_t k = 0; k < spec.before.size(); ++k) {
    entry.before.push_back({spec.before[k], {spec.name, 20 + static_cast<int>(k), 3}});
  }
  return entry;
}

inline std::vector<std::string> all_synthetic_names() {
  std::vector<std::string> names(std::begin(kSynthComponentNames), std::end(kSynthComponentNames));
  names.insert(names.end(), std::begin(kSynthResourceNames), std::end(kSynthResourceNames));
  return names;
}

// A pipeline of `count` synthetic systems with random phases, reads, writes, periods and a few
// exclusive systems.
inline std::vector<SystemSpec> random_pipeline(std::uint64_t seed, int count) {
  RandomStream rng(seed);
  const std::vector<std::string> data = all_synthetic_names();
  std::vector<SystemSpec> specs;
  for (int i = 0; i < count; ++i) {
    SystemSpec s;
    s.name = "s" + std::to_string(i);
    s.phase = static_cast<Phase>(rng.below(9));
    s.writes.push_back(data[rng.below(data.size())]);
    for (const std::string& d : data) {
      const double u = rng.uniform();
      if (u < 0.12 && std::find(s.writes.begin(), s.writes.end(), d) == s.writes.end()) {
        s.writes.push_back(d);
      } else if (u < 0.35 && std::find(s.writes.begin(), s.writes.end(), d) == s.writes.end()) {
        s.reads.push_back(d);
      }
    }
    s.exclusive = rng.uniform() < 0.08;
    const std::uint32_t periods[] = {1, 1, 1, 2, 3};
    s.period = periods[rng.below(5)];
    specs.push_back(std::move(s));
  }
  return specs;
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

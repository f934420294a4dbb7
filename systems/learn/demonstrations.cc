#include "systems/learn/demonstrations.h"

#include <optional>

#include "engine/core/errors.h"
#include "engine/nn/safetensors.h"
#include "engine/pipeline/scalar_format.h"

namespace ohprl::learn {

void Demonstrations::append(const double* o, const double* a, double r, bool d,
                            const double* next) {
  obs.insert(obs.end(), o, o + observation_size);
  next_obs.insert(next_obs.end(), next, next + observation_size);
  action.insert(action.end(), a, a + action_size);
  reward.push_back(static_cast<float>(r));
  done.push_back(d ? 1.0f : 0.0f);
}

void Demonstrations::append_all(const Demonstrations& other) {
  obs.insert(obs.end(), other.obs.begin(), other.obs.end());
  next_obs.insert(next_obs.end(), other.next_obs.begin(), other.next_obs.end());
  action.insert(action.end(), other.action.begin(), other.action.end());
  reward.insert(reward.end(), other.reward.begin(), other.reward.end());
  done.insert(done.end(), other.done.begin(), other.done.end());
}

void Demonstrations::clear() {
  obs.clear();
  next_obs.clear();
  action.clear();
  reward.clear();
  done.clear();
}

std::string describe_layout(const ObservationLayout& layout) {
  std::string out;
  for (const auto& f : layout.features) {
    out += (out.empty() ? "" : ",") + f.name + ":" + std::to_string(f.size);
    if (f.scale != 1.0) out += "*" + format_double(f.scale);  // scaled data is other data
  }
  return out;
}

void write_demonstrations(const std::string& path, const Demonstrations& d) {
  const auto n = static_cast<std::int64_t>(d.count());
  const auto s = static_cast<std::int64_t>(d.observation_size);
  const auto a = static_cast<std::int64_t>(d.action_size);
  nn::write_safetensors(path,
                        {nn::tensor("obs", d.obs, {n, s}), nn::tensor("action", d.action, {n, a}),
                         nn::tensor("reward", d.reward, {n}), nn::tensor("done", d.done, {n}),
                         nn::tensor("next_obs", d.next_obs, {n, s})},
                        {{"format", kDemonstrationFormat},
                         {"version", std::to_string(kDemonstrationVersion)},
                         {"observation_layout", d.observation_layout},
                         {"observation_size", std::to_string(d.observation_size)},
                         {"action_size", std::to_string(d.action_size)}});
}

Demonstrations read_demonstrations(const std::string& path, const std::string& expected_layout,
                                   std::size_t expected_observation_size,
                                   std::size_t expected_action_size) {
  const nn::SafetensorsFile file(path);
  const nn::FileKind kind{kDemonstrationFormat, kDemonstrationVersion, "a demonstrations file"};
  kind.check(file);
  auto meta = [&](const std::string& key) { return kind.metadata(file, key); };
  Demonstrations d;
  d.observation_layout = meta("observation_layout");
  // a size the file's own header states: a damaged one is refused, never parsed loosely
  const auto size_of = [&](const std::string& key) {
    const std::optional<std::int64_t> v = parse_int64(meta(key));
    if (!v || *v < 0) {
      throw RuntimeError(path + ": not a demonstrations file (metadata '" + key + "' is '" +
                         meta(key) + "', not a size)");
    }
    return static_cast<std::size_t>(*v);
  };
  d.observation_size = size_of("observation_size");
  d.action_size = size_of("action_size");
  if (!expected_layout.empty() && d.observation_layout != expected_layout) {
    throw RuntimeError(path + ": recorded with observations [" + d.observation_layout +
                       "], but this pipeline observes [" + expected_layout + "]");
  }
  if (d.observation_size != expected_observation_size) {
    throw RuntimeError(path + ": observations of " + std::to_string(d.observation_size) +
                       " values, this pipeline's have " +
                       std::to_string(expected_observation_size));
  }
  if (d.action_size != expected_action_size) {
    throw RuntimeError(path + ": actions of " + std::to_string(d.action_size) +
                       " values, this pipeline's have " + std::to_string(expected_action_size));
  }
  const std::size_t n = file.record("reward").bytes.size() / sizeof(float);
  d.obs = file.f32("obs", n * d.observation_size);
  d.action = file.f32("action", n * d.action_size);
  d.reward = file.f32("reward", n);
  d.done = file.f32("done", n);
  d.next_obs = file.f32("next_obs", n * d.observation_size);
  return d;
}

}  // namespace ohprl::learn

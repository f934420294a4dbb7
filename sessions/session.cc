#include "sessions/session.h"

#include "engine/core/errors.h"
#include "engine/core/text_format.h"
#include "systems/register_builtin.h"

namespace ohprl::sessions {

Pipeline load(const PipelineChoice& choice, const std::vector<ConfigOverride>& extra) {
  std::vector<ConfigOverride> overrides = choice.overrides;
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return load_pipeline(choice.file, builtin_registry(), overrides, choice.mode);
}

ConfigOverride set_string(const std::string& path, const std::string& text,
                          const std::string& origin) {
  return {path, json_quote(text), origin};  // a JSON string is a YAML double-quoted scalar
}

std::vector<std::string> systems_of_type(const Pipeline& pipeline, const std::string& type) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < pipeline.schedule->size(); ++i) {
    const SystemEntry& e = pipeline.schedule->entry(i);
    if (e.type == type && !e.after_reset) names.push_back(e.name);
  }
  return names;
}

std::string the_system_of_type(const Pipeline& pipeline, const std::string& type,
                               const std::string& why) {
  const std::vector<std::string> names = systems_of_type(pipeline, type);
  if (names.size() == 1) return names.front();
  const std::string where =
      pipeline.source + (pipeline.mode.empty() ? "" : " (mode " + pipeline.mode + ")");
  throw ConfigError({pipeline.source, 0, 0}, "systems",
                    where + " has " + std::to_string(names.size()) + " systems of type '" + type +
                        "'; " + why + " needs exactly one");
}

}  // namespace ohprl::sessions

#include "engine/schedule/world_setup.h"

#include "engine/core/errors.h"

namespace ohprl {

void populate_world(const Schedule& schedule, World& world) {
  const DataRegistry& registry = DataRegistry::instance();
  for (DataId id : schedule.data()) {
    if (!world.has(id)) world.add_default(id);
  }
  // systems that create data prepare first, so the others' prepare() can use it
  for (const bool creators : {true, false}) {
    for (std::size_t i = 0; i < schedule.size(); ++i) {
      if (schedule.entry(i).declaration.creates.empty() != !creators) continue;
      SystemContext context(world, schedule.binding(i), kPrepareTick, 0, nullptr);
      const SystemEntry& entry = schedule.entry(i);
      try {
        entry.system->prepare(context);
      } catch (const std::invalid_argument& e) {
        // a parameter that only the world can check (a body name the scene lacks)
        throw ConfigError(entry.mark, system_key(entry.name), e.what());
      }
    }
  }
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    for (DataId id : schedule.entry(i).declaration.touched()) {
      if (world.has(id)) continue;
      const SystemEntry& entry = schedule.entry(i);
      throw ConfigError(entry.mark, system_key(entry.name),
                        "resource '" + registry.info(id).name +
                            "' has no default constructor and no system's prepare() creates it");
    }
  }
}

}  // namespace ohprl

#include "engine/schedule/world_setup.h"

#include <algorithm>
#include <vector>

#include "engine/core/errors.h"
#include "engine/schedule/executor.h"

namespace ohprl {

void populate_world(const Schedule& schedule, World& world) {
  const DataRegistry& registry = DataRegistry::instance();
  for (DataId id : schedule.data()) {
    if (!world.has(id)) world.add_default(id);
  }
  const auto prepare = [&](std::size_t i) {
    SystemContext context(world, schedule.binding(i), kPrepareTick, 0, nullptr);
    const SystemEntry& entry = schedule.entry(i);
    try {
      entry.system->prepare(context);
    } catch (const std::invalid_argument& e) {
      // a parameter that only the world can check (a body name the scene lacks)
      throw ConfigError(entry.mark, system_key(entry.name), e.what());
    }
  };
  // systems that create data prepare first, so the others' prepare() can use it; a creator that
  // reads what another creates (the ray scene, from the loaded model) waits for that one
  // (an after_reset twin prepares nothing: its observe-phase original did)
  const auto twin = [&](std::size_t i) { return schedule.entry(i).after_reset; };
  std::vector<DataId> created_by_someone;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    if (twin(i)) continue;
    for (DataId id : schedule.entry(i).declaration.creates) created_by_someone.push_back(id);
  }
  const auto is_created = [&](DataId id) {
    return std::find(created_by_someone.begin(), created_by_someone.end(), id) !=
           created_by_someone.end();
  };
  std::vector<bool> done(schedule.size(), false);
  std::vector<DataId> ready;  // created so far
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < schedule.size(); ++i) {
      const Declaration& d = schedule.entry(i).declaration;
      if (done[i] || twin(i) || d.creates.empty()) continue;
      const bool waits = std::any_of(d.reads.begin(), d.reads.end(), [&](DataId id) {
        const bool own = std::find(d.creates.begin(), d.creates.end(), id) != d.creates.end();
        return !own && is_created(id) && std::find(ready.begin(), ready.end(), id) == ready.end();
      });
      if (waits) continue;
      prepare(i);
      done[i] = progress = true;
      ready.insert(ready.end(), d.creates.begin(), d.creates.end());
    }
  }
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const SystemEntry& entry = schedule.entry(i);
    if (!done[i] && !twin(i) && !entry.declaration.creates.empty()) {
      throw ConfigError(entry.mark, system_key(entry.name),
                        "its prepare() reads data that systems creating data in turn wait for "
                        "(a cycle of creators)");
    }
  }
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    if (!twin(i) && schedule.entry(i).declaration.creates.empty()) prepare(i);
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
  // the first decision needs the first observation: the resets of prepare() restarted every
  // entity, so the observe phase runs once for all of them
  world.mark_all_reset();
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    if (twin(i)) run_system(schedule, i, world, world.tick(), 0, nullptr, nullptr);
  }
  world.clear_resets();
}

void finish_systems(const Schedule& schedule, World& world) {
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const SystemEntry& entry = schedule.entry(i);
    if (entry.after_reset) continue;
    SystemContext context(world, schedule.binding(i), world.tick(), 0, nullptr);
    try {
      entry.system->finish(context);
    } catch (const AccessError&) {
      throw;
    } catch (const std::exception& e) {
      throw RuntimeError("system '" + entry.name + "' (type " + entry.type +
                         ") failed to finish: " + e.what());
    }
  }
}

}  // namespace ohprl

#include "engine/core/world.h"

#include <stdexcept>

namespace ohprl {

World::World(std::size_t entities, std::uint64_t seed) : entities_(entities), seed_(seed) {}

bool World::add_default(DataId id) {
  const DataInfo& info = DataRegistry::instance().info(id);
  std::unique_ptr<Storage> storage = info.make_default(entities_);
  if (!storage) return false;
  put(id, std::move(storage));
  return true;
}

void World::put(DataId id, std::unique_ptr<Storage> storage) {
  if (id >= storage_.size()) storage_.resize(id + 1);
  storage_[id] = std::move(storage);
}

Storage& World::require(DataId id) const {
  if (!has(id)) {
    const DataInfo& info = DataRegistry::instance().info(id);
    throw std::logic_error(std::string("the world holds no ") + to_string(info.kind) + " '" +
                           info.name + "'");
  }
  return *storage_[id];
}

std::vector<DataId> World::contents() const {
  std::vector<DataId> ids;
  for (DataId id = 0; id < storage_.size(); ++id) {
    if (storage_[id]) ids.push_back(id);
  }
  return ids;
}

}  // namespace ohprl

#include "engine/core/world.h"

#include <algorithm>
#include <stdexcept>

namespace ohprl {

World::World(std::size_t entities, std::uint64_t seed)
    : entities_(entities), seed_(seed), reset_marks_(entities, 0) {}

void World::mark_all_reset() noexcept {
  std::fill(reset_marks_.begin(), reset_marks_.end(), std::uint8_t{1});
  any_reset_.store(entities_ > 0, std::memory_order_relaxed);
}

void World::clear_resets() noexcept {
  if (!any_reset_.load(std::memory_order_relaxed)) return;
  std::fill(reset_marks_.begin(), reset_marks_.end(), std::uint8_t{0});
  any_reset_.store(false, std::memory_order_relaxed);
}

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

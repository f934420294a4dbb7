#include "engine/core/declaration.h"

#include <algorithm>

namespace ohprl {
namespace {

bool contains(const std::vector<DataId>& ids, DataId id) {
  return std::binary_search(ids.begin(), ids.end(), id);
}

void insert_sorted(std::vector<DataId>& ids, DataId id) {
  auto it = std::lower_bound(ids.begin(), ids.end(), id);
  if (it == ids.end() || *it != id) ids.insert(it, id);
}

}  // namespace

Declaration& Declaration::read(DataId id) {
  if (!contains(writes, id)) insert_sorted(reads, id);
  return *this;
}

Declaration& Declaration::write(DataId id) {
  auto it = std::lower_bound(reads.begin(), reads.end(), id);
  if (it != reads.end() && *it == id) reads.erase(it);
  insert_sorted(writes, id);
  return *this;
}

Declaration& Declaration::create(DataId id) {
  insert_sorted(creates, id);
  return read(id);
}

Access Declaration::prepare_access(DataId id) const {
  return contains(creates, id) ? Access::write : access(id);
}

Access Declaration::access(DataId id) const {
  if (contains(writes, id)) return Access::write;
  if (contains(reads, id)) return Access::read;
  return Access::none;
}

std::vector<DataId> Declaration::touched() const {
  std::vector<DataId> all;
  std::merge(reads.begin(), reads.end(), writes.begin(), writes.end(), std::back_inserter(all));
  return all;
}

}  // namespace ohprl

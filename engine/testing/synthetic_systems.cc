#include "engine/testing/synthetic_systems.h"

#include <chrono>
#include <stdexcept>
#include <thread>
#include <utility>

namespace ohprl::testing {
namespace {

std::atomic<AccessMonitor*> g_monitor{nullptr};

using ReadFn = const std::uint64_t* (*)(const SystemContext&);
using WriteFn = std::uint64_t* (*)(const SystemContext&);

// SynthComponent<K> and SynthResource<K> are one uint64_t each, so a pointer to the first element
// is a pointer to its value: one table of accessors covers all of them.
template <class T>
const std::uint64_t* read_values(const SystemContext& c) {
  if constexpr (T::kDataKind == DataKind::component) {
    return reinterpret_cast<const std::uint64_t*>(c.read<T>().data());
  } else {
    return &c.read<T>().value;
  }
}
template <class T>
std::uint64_t* write_values(const SystemContext& c) {
  if constexpr (T::kDataKind == DataKind::component) {
    return reinterpret_cast<std::uint64_t*>(c.write<T>().data());
  } else {
    return &c.write<T>().value;
  }
}

struct Accessors {
  DataId id;
  bool component;
  ReadFn read;
  WriteFn write;
};

template <std::size_t... C, std::size_t... R>
std::vector<Accessors> make_accessors(std::index_sequence<C...>, std::index_sequence<R...>) {
  return {Accessors{data_id<SynthComponent<C>>(), true, &read_values<SynthComponent<C>>,
                    &write_values<SynthComponent<C>>}...,
          Accessors{data_id<SynthResource<R>>(), false, &read_values<SynthResource<R>>,
                    &write_values<SynthResource<R>>}...};
}

const std::vector<Accessors>& accessors() {
  static const std::vector<Accessors> table = make_accessors(
      std::make_index_sequence<kSynthComponents>(), std::make_index_sequence<kSynthResources>());
  return table;
}

const Accessors& accessor(DataId id) {
  for (const Accessors& a : accessors()) {
    if (a.id == id) return a;
  }
  throw std::invalid_argument("not a synthetic datum");
}

std::vector<DataId> resolve(const std::vector<std::string>& names) {
  std::vector<DataId> ids;
  for (const std::string& name : names) ids.push_back(synthetic_data_id(name));
  return ids;
}

void spin_for(std::int64_t ns) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::nanoseconds(ns);
  while (std::chrono::steady_clock::now() < until) {
  }
}

}  // namespace

DataId synthetic_data_id(const std::string& name) {
  accessors();  // registers every synthetic type
  auto id = DataRegistry::instance().find(name);
  if (!id) throw std::invalid_argument("no synthetic datum named '" + name + "'");
  accessor(*id);
  return *id;
}

void AccessMonitor::enter(const Declaration& declaration) {
  for (DataId id : declaration.writes) {
    if (state_[id % kSlots].fetch_add(kWriter) != 0) violations.fetch_add(1);
  }
  for (DataId id : declaration.reads) {
    const std::int64_t before = state_[id % kSlots].fetch_add(1);
    if (before >= kWriter) violations.fetch_add(1);
    if (before > 0 && before < kWriter) reader_overlaps.fetch_add(1);
  }
}

void AccessMonitor::exit(const Declaration& declaration) {
  for (DataId id : declaration.writes) state_[id % kSlots].fetch_sub(kWriter);
  for (DataId id : declaration.reads) state_[id % kSlots].fetch_sub(1);
}

int AccessMonitor::readers_inside(DataId id) const {
  return static_cast<int>(state_[id % kSlots].load() % kWriter);
}

void set_access_monitor(AccessMonitor* monitor) noexcept {
  g_monitor.store(monitor);
}

SyntheticSystem::SyntheticSystem(Params params)
    : params_(std::move(params)), reads_(resolve(params_.reads)), writes_(resolve(params_.writes)) {
  if (params_.meet_reader && reads_.empty()) {
    throw std::invalid_argument("meet_reader needs something in reads");
  }
  declare(declared_);
}

namespace {

void declare_access(Declaration& declaration, const std::vector<DataId>& reads,
                    const std::vector<DataId>& writes) {
  for (DataId id : reads) declaration.read(id);
  for (DataId id : writes) declaration.write(id);
}

}  // namespace

void SyntheticSystem::declare(Declaration& declaration) const {
  declare_access(declaration, reads_, writes_);
}

void SyntheticSystem::run(SystemContext& context) const {
  AccessMonitor* monitor = g_monitor.load();
  if (monitor) monitor->enter(declared_);
  if (monitor && params_.meet_reader) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
    while (monitor->readers_inside(reads_[0]) < 2 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::yield();
    }
    spin_for(100000);  // stay a moment, so the other reader sees this one too
  }
  spin_for(params_.spin_ns);

  const std::size_t n = context.entities();
  const std::uint64_t key = stable_hash(context.system_name()) ^ mix64(context.tick());
  std::uint64_t all = key;
  for (std::size_t e = 0; e < n; ++e) {
    std::uint64_t h = mix64(key ^ e);
    for (DataId id : reads_) {
      const Accessors& a = accessor(id);
      h = mix64(h ^ a.read(context)[a.component ? e : 0]);
    }
    for (std::size_t k = 0; k < writes_.size(); ++k) {
      const Accessors& a = accessor(writes_[k]);
      if (!a.component) continue;
      std::uint64_t& value = a.write(context)[e];
      h = mix64(h ^ value);
      value = mix64(h + k);
    }
    all = mix64(all ^ h);
  }
  for (DataId id : writes_) {
    const Accessors& a = accessor(id);
    if (a.component) continue;
    std::uint64_t& value = *a.write(context);
    value = mix64(value ^ all);
  }
  if (monitor) monitor->exit(declared_);
}

EmptySystem::EmptySystem(Params params)
    : reads_(resolve(params.reads)), writes_(resolve(params.writes)) {}

void EmptySystem::declare(Declaration& declaration) const {
  declare_access(declaration, reads_, writes_);
}

void register_synthetic_systems(SystemRegistry& registry) {
  registry.add<SyntheticSystem>("synthetic", "folds what it reads into what it writes (tests)");
  registry.add<EmptySystem>("empty", "declares access, does nothing (scheduler overhead)");
}

namespace {

template <class T>
void append_state(const World& world, std::vector<std::uint64_t>& out) {
  if (!world.has<T>()) return;
  if constexpr (T::kDataKind == DataKind::component) {
    for (const T& v : world.components<T>()) out.push_back(v.value);
  } else {
    out.push_back(world.resource<T>().value);
  }
}

template <std::size_t... C, std::size_t... R>
void append_all(const World& world, std::vector<std::uint64_t>& out, std::index_sequence<C...>,
                std::index_sequence<R...>) {
  (append_state<SynthComponent<C>>(world, out), ...);
  (append_state<SynthResource<R>>(world, out), ...);
}

}  // namespace

std::vector<std::uint64_t> synthetic_state(const World& world) {
  std::vector<std::uint64_t> state;
  append_all(world, state, std::make_index_sequence<kSynthComponents>(),
             std::make_index_sequence<kSynthResources>());
  return state;
}

}  // namespace ohprl::testing

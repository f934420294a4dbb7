// Names and ids for component and resource types. A type gets its id the first time data_id<T>()
// is called; the id indexes the world's storage and the systems' access tables.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <unordered_map>
#include <vector>

namespace ohprl {

enum class DataKind { component, resource };

using DataId = std::uint32_t;

[[nodiscard]] const char* to_string(DataKind kind);

/// Marks a struct as a component: one value per entity, stored as a dense array.
/// Use inside the struct body: `struct JointState { OHPRL_COMPONENT(JointState); double q[7]; };`
#define OHPRL_COMPONENT(Type)                                                  \
  static constexpr ::ohprl::DataKind kDataKind = ::ohprl::DataKind::component; \
  static constexpr const char* kDataName = #Type

/// Marks a struct as a resource: one instance per pipeline (buffers, networks, maps, logs).
#define OHPRL_RESOURCE(Type)                                                  \
  static constexpr ::ohprl::DataKind kDataKind = ::ohprl::DataKind::resource; \
  static constexpr const char* kDataName = #Type

/// Type-erased storage for one component array or one resource.
class Storage {
 public:
  virtual ~Storage() = default;
};

template <class T>
class ComponentStorage final : public Storage {
 public:
  explicit ComponentStorage(std::size_t entities) : values(entities) {}
  std::vector<T> values;
};

template <class T>
class ResourceStorage final : public Storage {
 public:
  template <class... Args>
  explicit ResourceStorage(Args&&... args) : value(std::forward<Args>(args)...) {}
  T value;
};

struct DataInfo {
  DataId id = 0;
  std::string name;
  DataKind kind = DataKind::component;
  std::type_index type = typeid(void);
  /// Components: an array of `entities` value-initialised elements. Resources: a
  /// default-constructed instance, or null when the type has no default constructor.
  std::function<std::unique_ptr<Storage>(std::size_t entities)> make_default;
};

class DataRegistry {
 public:
  /// The process-wide registry: C++ types are process-wide too.
  static DataRegistry& instance();

  /// Registers T (idempotent). Two different types with the same name are an error.
  template <class T>
  DataId register_type();

  [[nodiscard]] const DataInfo& info(DataId id) const;
  [[nodiscard]] std::optional<DataId> find(std::string_view name) const;
  [[nodiscard]] std::size_t size() const;
  /// Names of all registered types of one kind, sorted (for error messages).
  [[nodiscard]] std::vector<std::string> names(DataKind kind) const;

 private:
  DataId add(DataInfo info);

  mutable std::mutex mutex_;
  std::deque<DataInfo> infos_;  // deque: references stay valid while types are added
  std::unordered_map<std::string, DataId> by_name_;
};

template <class T>
DataId DataRegistry::register_type() {
  static_assert(std::is_same_v<decltype(T::kDataKind), const DataKind>,
                "mark the type with OHPRL_COMPONENT(Type) or OHPRL_RESOURCE(Type)");
  DataInfo info;
  info.name = T::kDataName;
  info.kind = T::kDataKind;
  info.type = typeid(T);
  if constexpr (T::kDataKind == DataKind::component) {
    static_assert(std::is_default_constructible_v<T>, "components must be default-constructible");
    info.make_default = [](std::size_t n) { return std::make_unique<ComponentStorage<T>>(n); };
  } else if constexpr (std::is_default_constructible_v<T>) {
    info.make_default = [](std::size_t) { return std::make_unique<ResourceStorage<T>>(); };
  } else {
    info.make_default = [](std::size_t) { return std::unique_ptr<Storage>(); };
  }
  return add(std::move(info));
}

/// The id of T, registering it on first use.
template <class T>
DataId data_id() {
  static const DataId id = DataRegistry::instance().register_type<T>();
  return id;
}

}  // namespace ohprl

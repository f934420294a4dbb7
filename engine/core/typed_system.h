// A system whose access is written once, in its type, as EnTT's view<const A, B>:
//
//   class OnlineGateUpdate final
//       : public TypedSystem<Phase::update, const LearnerBatch, GateNetwork> { ... };
//
// `const T` is read, `T` is written, `Created<T>` is made in prepare() and only read afterwards.
// declare() is generated from the list, and run() receives a View whose get<T>() hands out the
// component array (Span) or the resource (reference), const where the list says so. Asking for
// data the list does not name is a compile error; the view fetches each datum once per run
// through the checked SystemContext. A system whose access depends on its parameters adds it in
// declare_extra() and reaches it through the context, as an untyped System does.
#pragma once

#include <cstddef>
#include <tuple>
#include <type_traits>

#include "engine/core/declaration.h"
#include "engine/core/system.h"
#include "engine/core/system_context.h"

namespace ohprl {

/// Data a system creates in prepare() and only reads during ticks.
template <class T>
struct Created {};

namespace typed_detail {

template <class D>
struct AccessOf {
  using Data = std::remove_const_t<D>;
  static constexpr bool writes = !std::is_const_v<D>;
  static constexpr bool creates = false;
};
template <class T>
struct AccessOf<Created<T>> {
  using Data = T;
  static constexpr bool writes = false;
  static constexpr bool creates = true;
};

template <class D>
using DataOf = typename AccessOf<D>::Data;

// what the view keeps per datum: a span for components, a pointer for resources
template <class D>
struct Handle {
  using T = DataOf<D>;
  using Element = std::conditional_t<AccessOf<D>::writes, T, const T>;
  using type = std::conditional_t<T::kDataKind == DataKind::component, Span<Element>, Element*>;
};

template <class D>
typename Handle<D>::type fetch(const SystemContext& context) {
  using T = DataOf<D>;
  if constexpr (T::kDataKind == DataKind::component) {
    if constexpr (AccessOf<D>::writes) {
      return context.template write<T>();
    } else {
      return context.template read<T>();
    }
  } else {
    if constexpr (AccessOf<D>::writes) {
      return &context.template write<T>();
    } else {
      return &context.template read<T>();
    }
  }
}

template <class D>
void declare_one(Declaration& d) {
  using T = DataOf<D>;
  if constexpr (AccessOf<D>::creates) {
    d.create<T>();
  } else if constexpr (AccessOf<D>::writes) {
    d.write<T>();
  } else {
    d.read<T>();
  }
}

// the position of T in the list (as const T, T or Created<T>), or the list's size
template <class T, class... D>
constexpr std::size_t index_of() {
  std::size_t i = 0, found = sizeof...(D);
  ((found = std::is_same_v<T, DataOf<D>> && found == sizeof...(D) ? i : found, ++i), ...);
  return found;
}

}  // namespace typed_detail

/// The declared data of one run of a TypedSystem.
template <class... D>
class SystemView {
 public:
  explicit SystemView(const SystemContext& context)
      : handles_(typed_detail::fetch<D>(context)...) {}

  /// The component array (Span<const T> or Span<T>) or resource (const T& or T&) named T.
  template <class T>
  [[nodiscard]] decltype(auto) get() const {
    constexpr std::size_t i = typed_detail::index_of<T, D...>();
    static_assert(i < sizeof...(D), "the system's type does not declare this data");
    const auto& handle = std::get<i>(handles_);
    if constexpr (T::kDataKind == DataKind::component) {
      return handle;
    } else {
      return *handle;
    }
  }

 private:
  std::tuple<typename typed_detail::Handle<D>::type...> handles_;
};

template <Phase P, class... D>
class TypedSystem : public System {
 public:
  using View = SystemView<D...>;

  void declare(Declaration& d) const final {
    declare_listed(d);
    declare_extra(d);
  }
  /// The phase and the data the type lists, without an instance (for listings; what
  /// declare_extra() adds depends on the parameters).
  static void declare_listed(Declaration& d) {
    d.in_phase(P);
    (typed_detail::declare_one<D>(d), ...);
  }
  void run(SystemContext& context) const final {
    const View view(context);
    run(context, view);
  }
  /// One tick's work on the declared data.
  virtual void run(SystemContext& context, const View& view) const = 0;

 protected:
  /// Access that depends on the parameters (reached through the context in run()).
  virtual void declare_extra(Declaration& /*d*/) const {}
};

}  // namespace ohprl

// Synthetic components and systems for scheduler tests and benchmarks. A `synthetic` system reads
// and writes the synthetic data named in its parameters and folds everything it reads into what
// it writes with a hash, so any reordering of conflicting systems changes the final state.
// An `empty` system declares the same way and does nothing (scheduler overhead).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/system.h"
#include "engine/core/system_context.h"
#include "engine/pipeline/system_registry.h"

namespace ohprl::testing {

inline constexpr int kSynthComponents = 12;
inline constexpr int kSynthResources = 4;

inline constexpr const char* kSynthComponentNames[kSynthComponents] = {
    "Synth0", "Synth1", "Synth2", "Synth3", "Synth4",  "Synth5",
    "Synth6", "Synth7", "Synth8", "Synth9", "Synth10", "Synth11"};
inline constexpr const char* kSynthResourceNames[kSynthResources] = {
    "SynthResource0", "SynthResource1", "SynthResource2", "SynthResource3"};

template <int K>
struct SynthComponent {
  static constexpr DataKind kDataKind = DataKind::component;
  static constexpr const char* kDataName = kSynthComponentNames[K];
  std::uint64_t value = 0;
};

template <int K>
struct SynthResource {
  static constexpr DataKind kDataKind = DataKind::resource;
  static constexpr const char* kDataName = kSynthResourceNames[K];
  std::uint64_t value = 0;
};

/// Registers every synthetic type; returns the id of a synthetic datum by name, or throws.
DataId synthetic_data_id(const std::string& name);

/// Counts, per datum, who is inside a system that touches it; flags a writer that overlaps
/// anyone and records reader overlaps. Tests install one with set_access_monitor().
class AccessMonitor {
 public:
  static constexpr int kSlots = 256;
  void enter(const Declaration& declaration);
  void exit(const Declaration& declaration);
  [[nodiscard]] int readers_inside(DataId id) const;

  std::atomic<int> violations{0};
  std::atomic<int> reader_overlaps{0};

 private:
  // readers + kWriter * writers, per DataId
  static constexpr std::int64_t kWriter = 1 << 20;
  std::array<std::atomic<std::int64_t>, kSlots> state_{};
};

void set_access_monitor(AccessMonitor* monitor) noexcept;

class SyntheticSystem final : public System {
 public:
  struct Params {
    std::vector<std::string> reads;
    std::vector<std::string> writes;
    std::int64_t spin_ns = 0;  // busy work, to widen windows in concurrency tests
    bool meet_reader = false;  // wait (up to 0.2 s) until another reader of reads[0] is inside
    template <class V>
    void visit(V& v) {
      v("reads", reads, Spec("synthetic data read (Synth0.., SynthResource0..)"));
      v("writes", writes, Spec("synthetic data written"));
      v("spin_ns", spin_ns, Spec("busy-wait per run").min(0));
      v("meet_reader", meet_reader, Spec("wait for another reader of reads[0]"));
    }
  };
  explicit SyntheticSystem(Params params);
  void declare(Declaration& declaration) const override;
  void run(SystemContext& context) const override;

 private:
  Params params_;
  std::vector<DataId> reads_;
  std::vector<DataId> writes_;
  Declaration declared_;
};

class EmptySystem final : public System {
 public:
  struct Params {
    std::vector<std::string> reads;
    std::vector<std::string> writes;
    template <class V>
    void visit(V& v) {
      v("reads", reads, Spec("synthetic data read"));
      v("writes", writes, Spec("synthetic data written"));
    }
  };
  explicit EmptySystem(Params params);
  void declare(Declaration& declaration) const override;
  void run(SystemContext& /*context*/) const override {}

 private:
  std::vector<DataId> reads_;
  std::vector<DataId> writes_;
};

/// Registers `synthetic` and `empty`.
void register_synthetic_systems(SystemRegistry& registry);

/// A deterministic fingerprint of every synthetic datum in the world.
[[nodiscard]] std::vector<std::uint64_t> synthetic_state(const World& world);

}  // namespace ohprl::testing

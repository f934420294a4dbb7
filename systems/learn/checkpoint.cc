#include "systems/learn/checkpoint.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <utility>

#include "components/baselines.h"
#include "components/episode.h"
#include "components/learner.h"
#include "components/operator.h"
#include "components/replay.h"
#include "engine/core/errors.h"
#include "engine/nn/safetensors.h"
#include "systems/learn/demonstrations.h"

namespace ohprl::learn {
namespace {

using nn::TensorRecord;

std::string describe(const LearnerConfig& c) {
  std::string hidden;
  for (std::int64_t h : c.hidden) hidden += (hidden.empty() ? "" : "x") + std::to_string(h);
  return "obs " + std::to_string(c.observation_size) + ", actions " +
         std::to_string(c.action_size) + ", hidden " + hidden + ", critics " +
         std::to_string(c.critics) + (c.layer_norm ? ", layer norm" : "");
}

// one tensor per block of a flat buffer (values, or an optimiser's moment laid out alike)
void add_blocks(std::vector<TensorRecord>& out, const std::string& group,
                const nn::Parameters<float>& layout, const nn::Buffer<float>& flat) {
  for (const nn::ParameterBlock& b : layout.blocks()) {
    std::vector<float> v(flat.begin() + static_cast<std::ptrdiff_t>(b.offset),
                         flat.begin() + static_cast<std::ptrdiff_t>(b.offset + b.size()));
    // a column vector is stored as a plain vector, a matrix as [inputs, outputs]
    out.push_back(nn::tensor(group + "/" + b.name, v,
                             b.cols == 1 ? std::vector<std::int64_t>{b.rows}
                                         : std::vector<std::int64_t>{b.cols, b.rows}));
  }
}

// the reverse, into a staging copy
void read_blocks(const nn::SafetensorsFile& file, const std::string& group,
                 const nn::Parameters<float>& layout, std::vector<float>& flat) {
  flat.resize(layout.size());
  for (const nn::ParameterBlock& b : layout.blocks()) {
    const std::string name = group + "/" + b.name;
    const TensorRecord& r = file.record(name);
    const std::vector<std::int64_t> shape =
        b.cols == 1 ? std::vector<std::int64_t>{b.rows} : std::vector<std::int64_t>{b.cols, b.rows};
    if (r.shape != shape) {
      throw RuntimeError(file.path() + ": tensor '" + name +
                         "' has another shape than this "
                         "pipeline's network (a checkpoint of a different configuration?)");
    }
    const std::vector<float> v = file.f32(name, b.size());
    std::copy(v.begin(), v.end(), flat.begin() + static_cast<std::ptrdiff_t>(b.offset));
  }
}

// a trained parameter set with its optimiser, as one checkpoint group
struct OptimizerGroup {
  const char* name;
  nn::Parameters<float>* params;
  nn::Adam<float>* optimizer;
};

// the learner's resources the pipeline has (a method may lack the gate, say)
std::vector<OptimizerGroup> optimizer_groups(World& world) {
  std::vector<OptimizerGroup> out;
  if (world.has<ActorNetwork>()) {
    ActorNetwork& a = world.resource<ActorNetwork>();
    out.push_back({"actor", &a.params, &a.optimizer});
  }
  if (world.has<CriticNetworks>()) {
    CriticNetworks& c = world.resource<CriticNetworks>();
    out.push_back({"critic", &c.params, &c.optimizer});
  }
  if (world.has<GateNetwork>()) {
    GateNetwork& g = world.resource<GateNetwork>();
    out.push_back({"gate", &g.params, &g.optimizer});
  }
  if (world.has<Temperature>()) {
    Temperature& t = world.resource<Temperature>();
    out.push_back({"temperature", &t.param, &t.optimizer});
  }
  // the baselines' networks (components/baselines.h)
  if (world.has<CostCritic>()) {
    CostCritic& c = world.resource<CostCritic>();
    out.push_back({"cost", &c.params, &c.optimizer});
  }
  if (world.has<ImitationPolicy>()) {
    ImitationPolicy& p = world.resource<ImitationPolicy>();
    out.push_back({"imitation", &p.params, &p.optimizer});
  }
  if (world.has<Multiplier>()) {
    Multiplier& m = world.resource<Multiplier>();
    out.push_back({"multiplier", &m.params, &m.optimizer});
  }
  return out;
}

// parameter sets kept without an optimiser: the Polyak targets
struct TargetGroup {
  const char* name;
  nn::Parameters<float>* params;
};
std::vector<TargetGroup> target_groups(World& world) {
  std::vector<TargetGroup> out;
  if (world.has<CriticNetworks>())
    out.push_back({"target", &world.resource<CriticNetworks>().target});
  if (world.has<CostCritic>()) out.push_back({"cost_target", &world.resource<CostCritic>().target});
  if (world.has<TargetActor>())
    out.push_back({"target_actor", &world.resource<TargetActor>().params});
  return out;
}

// the learner's counters: iterations, critic updates, then each resource's refused steps
struct Counters {
  std::int64_t* iterations = nullptr;
  std::int64_t* critic_updates = nullptr;
  std::vector<std::int64_t*> skipped;  // critic, actor gradient, gate, temperature
};
Counters counters_of(World& world) {
  Counters c;
  std::int64_t* none = nullptr;
  auto skipped = [&](auto* r) { c.skipped.push_back(r != nullptr ? &r->skipped : none); };
  ActorNetwork* actor = world.has<ActorNetwork>() ? &world.resource<ActorNetwork>() : nullptr;
  CriticNetworks* critic =
      world.has<CriticNetworks>() ? &world.resource<CriticNetworks>() : nullptr;
  if (actor != nullptr) c.iterations = &actor->iterations;
  if (critic != nullptr) c.critic_updates = &critic->updates;
  skipped(critic);
  skipped(world.has<ActorGradient>() ? &world.resource<ActorGradient>() : nullptr);
  skipped(world.has<GateNetwork>() ? &world.resource<GateNetwork>() : nullptr);
  skipped(world.has<Temperature>() ? &world.resource<Temperature>() : nullptr);
  return c;
}

// only the filled slots (the first size(): a ring fills from slot 0 and stays full once it wraps)
void add_ring(std::vector<TensorRecord>& out, const std::string& name, const ReplayRing& r) {
  const auto n = static_cast<std::int64_t>(r.size());
  const auto obs = static_cast<std::int64_t>(r.observation_size());
  const auto act = static_cast<std::int64_t>(r.action_size());
  const auto head = [n](const std::vector<float>& v, std::int64_t width) {
    return std::vector<float>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n * width));
  };
  out.push_back(nn::tensor(name + "/obs", head(r.obs, obs), {n, obs}));
  out.push_back(nn::tensor(name + "/action", head(r.action, act), {n, act}));
  if (r.has_weak_action())
    out.push_back(nn::tensor(name + "/weak_action", head(r.weak, act), {n, act}));
  out.push_back(nn::tensor(name + "/reward", head(r.reward, 1), {n}));
  out.push_back(nn::tensor(name + "/done", head(r.done, 1), {n}));
  out.push_back(nn::tensor(name + "/next_obs", head(r.next_obs, obs), {n, obs}));
  out.push_back(nn::tensor(name + "/segment_start", head(r.segment_start, 1), {n}));
  out.push_back(nn::tensor(name + "/demo", head(r.demo, 1), {n}));
  out.push_back(nn::tensor(name + "/kind", head(r.kind, 1), {n}));
  out.push_back(nn::tensor(name + "/capacity",
                           std::vector<std::int64_t>{static_cast<std::int64_t>(r.capacity())}));
  out.push_back(nn::tensor(name + "/position",
                           std::vector<std::int64_t>{static_cast<std::int64_t>(r.size()),
                                                     static_cast<std::int64_t>(r.next_slot()),
                                                     static_cast<std::int64_t>(r.inserted())}));
}

// checks everything first; returns the assignment to run once all of the file has checked out
std::function<void()> read_ring(const nn::SafetensorsFile& f, const std::string& name,
                                ReplayRing& r) {
  const std::size_t cap = r.capacity(), obs = r.observation_size(), act = r.action_size();
  if (f.i64(name + "/capacity", 1)[0] != static_cast<std::int64_t>(cap)) {
    throw RuntimeError(f.path() + ": replay buffer '" + name + "' of another capacity (" +
                       std::to_string(f.i64(name + "/capacity", 1)[0]) + ", this pipeline's " +
                       std::to_string(cap) + ")");
  }
  const std::vector<std::int64_t> pos = f.i64(name + "/position", 3);
  if (pos[0] < 0 || pos[1] < 0 || pos[2] < 0 || static_cast<std::size_t>(pos[0]) > cap ||
      static_cast<std::size_t>(pos[1]) >= cap ||
      (static_cast<std::size_t>(pos[0]) < cap && pos[1] != pos[0]) ||  // not yet wrapped
      pos[2] < pos[0]) {
    throw RuntimeError(f.path() + ": replay buffer '" + name + "' has an impossible position");
  }
  const auto n = static_cast<std::size_t>(pos[0]);
  const auto expect_shape = [&](const std::string& tensor, std::vector<std::int64_t> shape) {
    if (f.record(name + "/" + tensor).shape != shape) {
      throw RuntimeError(f.path() + ": replay buffer '" + name + "' of another size");
    }
  };
  expect_shape("obs", {static_cast<std::int64_t>(n), static_cast<std::int64_t>(obs)});
  expect_shape("action", {static_cast<std::int64_t>(n), static_cast<std::int64_t>(act)});
  auto staged = std::make_shared<ReplayRing>(r);
  // the file's slots first, the rest of the ring empty
  const auto load = [&](std::vector<float>& into, const std::string& tensor, std::size_t width) {
    const std::vector<float> v = f.f32(name + "/" + tensor, n * width);
    std::fill(into.begin(), into.end(), 0.0f);
    std::copy(v.begin(), v.end(), into.begin());
  };
  load(staged->obs, "obs", obs);
  load(staged->action, "action", act);
  if (r.has_weak_action()) load(staged->weak, "weak_action", act);
  load(staged->reward, "reward", 1);
  load(staged->done, "done", 1);
  load(staged->next_obs, "next_obs", obs);
  // the rows' flags, absent from older files: no onsets, no demonstrations (before the
  // baselines), every correction clean (before the operator's kinds)
  for (auto [column, tensor] :
       {std::pair{&staged->segment_start, "segment_start"}, std::pair{&staged->demo, "demo"},
        std::pair{&staged->kind, "kind"}}) {
    if (f.has(name + "/" + tensor)) {
      load(*column, tensor, 1);
    } else {
      std::fill(column->begin(), column->end(), 0.0f);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const float k = staged->kind[i];
    if (!(k >= 0.0f && k < static_cast<float>(kTakeoverKinds)) || k != std::floor(k)) {
      throw RuntimeError(f.path() + ": replay buffer '" + name + "' row " + std::to_string(i) +
                         " has a correction kind that is none of the " +
                         std::to_string(kTakeoverKinds) + " kinds");
    }
  }
  staged->restore(n, static_cast<std::size_t>(pos[1]), static_cast<std::uint64_t>(pos[2]));
  return [&r, staged] { r = *staged; };
}

constexpr std::int64_t kEpisodeColumns = 8;  // the integer fields of an EpisodeRecord

// the finished episodes, so that a resumed run's metrics continue the interrupted run's
void add_episodes(std::vector<TensorRecord>& out, const EpisodeLog& log) {
  const auto n = static_cast<std::int64_t>(log.records.size());
  std::vector<std::int64_t> ints;
  std::vector<double> returns;
  ints.reserve(log.records.size() * kEpisodeColumns);
  for (const EpisodeRecord& r : log.records) {
    for (std::int64_t v :
         {static_cast<std::int64_t>(r.end_tick), static_cast<std::int64_t>(r.entity), r.episode,
          r.length, std::int64_t{r.success}, static_cast<std::int64_t>(r.event), r.takeover_steps,
          r.takeover_segments}) {
      ints.push_back(v);
    }
    returns.push_back(r.episode_return);
  }
  out.push_back(nn::tensor("episodes/fields", ints, {n, kEpisodeColumns}));
  out.push_back(nn::tensor("episodes/return", returns, {n}));
  // the takeovers by cause (unsafe, imminent, stall); checkpoints before them have none
  std::vector<std::int64_t> causes;
  causes.reserve(log.records.size() * 3);
  for (const EpisodeRecord& r : log.records) {
    for (std::int64_t v : {r.takeovers_unsafe, r.takeovers_imminent, r.takeovers_stall}) {
      causes.push_back(v);
    }
  }
  out.push_back(nn::tensor("episodes/takeover_causes", causes, {n, 3}));
  // the takeovers by kind of correction (clean, wrong, unneeded, novice, late); older
  // checkpoints have none
  std::vector<std::int64_t> kinds;
  kinds.reserve(log.records.size() * kTakeoverKinds);
  for (const EpisodeRecord& r : log.records) {
    for (std::int64_t v : r.takeovers_by_kind) kinds.push_back(v);
  }
  out.push_back(nn::tensor("episodes/takeover_kinds", kinds, {n, kTakeoverKinds}));
  // a reward classifier's verdicts, when it judged: judged, true success, false pos, false neg
  if (std::none_of(log.records.begin(), log.records.end(),
                   [](const EpisodeRecord& r) { return r.classifier_judged; })) {
    return;
  }
  std::vector<std::int64_t> reward;
  for (const EpisodeRecord& r : log.records) {
    for (std::int64_t v : {std::int64_t{r.classifier_judged}, std::int64_t{r.true_success},
                           r.reward_false_positives, r.reward_false_negatives}) {
      reward.push_back(v);
    }
  }
  out.push_back(nn::tensor("episodes/reward_classifier", reward, {n, 4}));
}

// learner.csv's rows, so that a resumed run's file still starts at the first one
constexpr auto kLearnerStatColumns = static_cast<std::int64_t>(LearnerStats::kCount);

void add_learner_log(std::vector<TensorRecord>& out, const LearnerLog& log) {
  std::vector<std::int64_t> counters;
  std::vector<double> stats;
  for (const LearnerRow& r : log.rows) {
    counters.push_back(static_cast<std::int64_t>(r.step));
    counters.push_back(r.iterations);
    for (double v : r.stats.values()) stats.push_back(v);
  }
  const auto n = static_cast<std::int64_t>(log.rows.size());
  out.push_back(nn::tensor("learner_log/counters", counters, {n, 2}));
  out.push_back(nn::tensor("learner_log/stats", stats, {n, kLearnerStatColumns}));
}

std::function<void()> read_learner_log(const nn::SafetensorsFile& f, LearnerLog& log) {
  const std::vector<std::int64_t> shape = f.record("learner_log/stats").shape;
  // older files: the scalars only (before the gate's values by source), or those values without
  // the baselines' terms
  const bool known =
      shape.size() == 2 && (shape[1] == kLearnerStatColumns ||
                            shape[1] == static_cast<std::int64_t>(LearnerStats::kScalars) ||
                            shape[1] == static_cast<std::int64_t>(LearnerStats::kWithSources));
  if (!known || f.record("learner_log/counters").shape != std::vector<std::int64_t>{shape[0], 2}) {
    throw RuntimeError(f.path() + ": the learner log's tensors have unexpected shapes");
  }
  const auto n = static_cast<std::size_t>(shape[0]);
  const std::vector<std::int64_t> counters = f.i64("learner_log/counters", 2 * n);
  const auto columns = static_cast<std::size_t>(shape[1]);
  const std::vector<double> stats = f.f64("learner_log/stats", n * columns);
  std::vector<LearnerRow> rows(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (counters[2 * i] < 0)
      throw RuntimeError(f.path() + ": a learner log row at a negative step");
    rows[i].step = static_cast<std::uint64_t>(counters[2 * i]);
    rows[i].iterations = counters[2 * i + 1];
    rows[i].stats = LearnerStats::from_values(&stats[i * columns], columns);
  }
  return [&log, rows = std::move(rows)] { log.rows = rows; };
}

std::function<void()> read_episodes(const nn::SafetensorsFile& f, EpisodeLog& log) {
  const std::vector<double> returns = f.f64("episodes/return", 0);
  const std::vector<std::int64_t> shape{static_cast<std::int64_t>(returns.size()), kEpisodeColumns};
  if (f.record("episodes/fields").shape != shape) {
    throw RuntimeError(f.path() + ": the episode log's fields are not " +
                       std::to_string(kEpisodeColumns) + " per episode returned");
  }
  const std::vector<std::int64_t> ints =
      f.i64("episodes/fields", returns.size() * static_cast<std::size_t>(kEpisodeColumns));
  auto records = std::make_shared<std::vector<EpisodeRecord>>(returns.size());
  for (std::size_t i = 0; i < returns.size(); ++i) {
    const std::int64_t* v = ints.data() + i * static_cast<std::size_t>(kEpisodeColumns);
    if (v[5] < 0 || v[5] > static_cast<std::int64_t>(TaskEvent::time_limit)) {
      throw RuntimeError(f.path() + ": episode " + std::to_string(i) + " has an unknown end event");
    }
    EpisodeRecord& r = (*records)[i];
    r.end_tick = static_cast<std::uint64_t>(v[0]);
    r.entity = static_cast<std::uint64_t>(v[1]);
    r.episode = v[2];
    r.length = v[3];
    r.success = v[4] != 0;
    r.event = static_cast<TaskEvent>(v[5]);
    r.takeover_steps = v[6];
    r.takeover_segments = v[7];
    r.episode_return = returns[i];
  }
  if (f.has("episodes/takeover_causes")) {
    if (f.record("episodes/takeover_causes").shape != std::vector<std::int64_t>{shape[0], 3}) {
      throw RuntimeError(f.path() + ": the episode log's takeover causes are not 3 per episode");
    }
    const std::vector<std::int64_t> v = f.i64("episodes/takeover_causes", returns.size() * 3);
    for (std::size_t i = 0; i < returns.size(); ++i) {
      const std::int64_t* c = v.data() + 3 * i;
      EpisodeRecord& r = (*records)[i];
      // each within what is left of the segments, so that no sum can overflow
      const std::int64_t segments = r.takeover_segments;
      if (c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] > segments || c[1] > segments - c[0] ||
          c[2] > segments - c[0] - c[1]) {
        throw RuntimeError(f.path() + ": episode " + std::to_string(i) +
                           " has more takeovers by cause than takeovers");
      }
      r.takeovers_unsafe = c[0];
      r.takeovers_imminent = c[1];
      r.takeovers_stall = c[2];
    }
  }
  if (!f.has("episodes/takeover_kinds")) {  // from before the kinds: every correction clean
    for (EpisodeRecord& r : *records) r.takeovers_by_kind = {r.takeover_segments, 0, 0, 0, 0};
  }
  if (f.has("episodes/takeover_kinds")) {
    const std::vector<std::int64_t> want{shape[0], kTakeoverKinds};
    if (f.record("episodes/takeover_kinds").shape != want) {
      throw RuntimeError(f.path() + ": the episode log's takeover kinds are not " +
                         std::to_string(kTakeoverKinds) + " per episode");
    }
    const std::vector<std::int64_t> v =
        f.i64("episodes/takeover_kinds", returns.size() * kTakeoverKinds);
    for (std::size_t i = 0; i < returns.size(); ++i) {
      EpisodeRecord& r = (*records)[i];
      std::int64_t left = r.takeover_segments;  // each within what is left: no sum overflows
      for (int k = 0; k < kTakeoverKinds; ++k) {
        const std::int64_t c = v[i * kTakeoverKinds + static_cast<std::size_t>(k)];
        if (c < 0 || c > left) {
          throw RuntimeError(f.path() + ": episode " + std::to_string(i) +
                             " has more takeovers by kind than takeovers");
        }
        left -= c;
        r.takeovers_by_kind[static_cast<std::size_t>(k)] = c;
      }
    }
  }
  if (f.has("episodes/reward_classifier")) {
    if (f.record("episodes/reward_classifier").shape != std::vector<std::int64_t>{shape[0], 4}) {
      throw RuntimeError(f.path() +
                         ": the episode log's reward classifier columns are not 4 per "
                         "episode");
    }
    const std::vector<std::int64_t> v = f.i64("episodes/reward_classifier", returns.size() * 4);
    for (std::size_t i = 0; i < returns.size(); ++i) {
      const std::int64_t* c = v.data() + 4 * i;
      if (c[0] < 0 || c[0] > 1 || c[1] < 0 || c[1] > 1 || c[2] < 0 || c[3] < 0) {
        throw RuntimeError(f.path() + ": episode " + std::to_string(i) +
                           " has malformed reward classifier columns");
      }
      EpisodeRecord& r = (*records)[i];
      r.classifier_judged = v[4 * i] != 0;
      r.true_success = v[4 * i + 1] != 0;
      r.reward_false_positives = v[4 * i + 2];
      r.reward_false_negatives = v[4 * i + 3];
    }
  }
  return [&log, records] { log.records = std::move(*records); };
}

// the episodes under way after a resume take the numbers after each entity's last logged one
// (the episode a stop interrupted is dropped, and its number with it)
void continue_episode_numbers(World& world) {
  if (!world.has<EpisodeLog>() || !world.has<EpisodeClock>()) return;
  const auto clocks = world.components<EpisodeClock>();
  for (const EpisodeRecord& r : world.resource<EpisodeLog>().records) {
    if (r.entity >= clocks.size()) continue;
    EpisodeClock& clock = clocks[r.entity];
    clock.episode = std::max(clock.episode, r.episode + 1);
  }
}

}  // namespace

void save_checkpoint(const std::string& path, const World& const_world) {
  // the world is only read; the groups' accessors are shared with loading
  World& world = const_cast<World&>(const_world);
  if (!world.has<PolicySnapshot>() || !world.has<ActorNetwork>()) {
    throw RuntimeError("cannot checkpoint: the pipeline has no learner (learner_setup)");
  }
  if (world.has<ActorGradient>() &&
      world.resource<ActorGradient>().state != ActorGradient::State::empty) {
    throw RuntimeError(
        "cannot checkpoint in the middle of a learner iteration (an actor gradient "
        "is waiting for actor_step); checkpoint between ticks");
  }
  const LearnerConfig& config = world.resource<PolicySnapshot>().config;
  std::vector<TensorRecord> tensors;
  for (const OptimizerGroup& g : optimizer_groups(world)) {
    const nn::Parameters<float>& p = *g.params;
    const nn::Adam<float>& adam = *g.optimizer;
    add_blocks(tensors, g.name, p, p.values());
    add_blocks(tensors, std::string(g.name) + ".adam_m", p, adam.first_moment());
    add_blocks(tensors, std::string(g.name) + ".adam_v", p, adam.second_moment());
    tensors.push_back(nn::tensor(std::string(g.name) + ".adam_counts",
                                 std::vector<std::int64_t>{adam.steps(), adam.skipped()}));
  }
  for (const TargetGroup& g : target_groups(world)) {
    add_blocks(tensors, g.name, *g.params, g.params->values());
  }
  if (world.has<ImitationPolicy>()) {
    const ImitationPolicy& p = world.resource<ImitationPolicy>();
    tensors.push_back(nn::tensor(
        "imitation.counters",
        std::vector<std::int64_t>{static_cast<std::int64_t>(p.trained_at), p.steps, p.skipped}));
  }
  const Counters counters = counters_of(world);
  const auto value = [](const std::int64_t* p) { return p != nullptr ? *p : 0; };
  std::int64_t skipped_total = 0;
  std::vector<std::int64_t> skipped;
  for (const std::int64_t* p : counters.skipped) {
    skipped.push_back(value(p));
    skipped_total += value(p);
  }
  tensors.push_back(
      nn::tensor("learner.counters",
                 std::vector<std::int64_t>{value(counters.iterations),
                                           value(counters.critic_updates), skipped_total}));
  tensors.push_back(nn::tensor("learner.skipped", skipped));
  if (world.has<OnlineBuffer>()) add_ring(tensors, "online", world.resource<OnlineBuffer>().ring);
  if (world.has<PreferenceBuffer>()) {
    add_ring(tensors, "preference", world.resource<PreferenceBuffer>().ring);
  }
  if (world.has<PolicySnapshot>()) {
    const PolicySnapshot& s = world.resource<PolicySnapshot>();
    tensors.push_back(nn::tensor("snapshot.actor",
                                 std::vector<float>(s.actor_values.begin(), s.actor_values.end())));
    tensors.push_back(nn::tensor("snapshot.version", std::vector<std::int64_t>{s.version}));
  }
  if (world.has<EpisodeLog>()) add_episodes(tensors, world.resource<EpisodeLog>());
  if (world.has<LearnerLog>()) add_learner_log(tensors, world.resource<LearnerLog>());
  tensors.push_back(
      nn::tensor("world.tick", std::vector<std::int64_t>{static_cast<std::int64_t>(world.tick())}));
  tensors.push_back(nn::tensor(
      "world.learner_tick",
      std::vector<std::int64_t>{static_cast<std::int64_t>(world.tick(Timeline::learner))}));
  std::map<std::string, std::string> metadata = {{"format", kCheckpointFormat},
                                                 {"version", std::to_string(kCheckpointVersion)},
                                                 {"learner", describe(config)}};
  // what the networks' inputs are: with image features, which cameras and encoder made them
  if (world.has<ObservationLayout>()) {
    metadata["observation_layout"] = describe_layout(world.resource<ObservationLayout>());
  }
  nn::write_safetensors(path, tensors, metadata);
}

void load_checkpoint(const std::string& path, World& world) {
  const nn::SafetensorsFile f(path);
  auto meta = [&](const std::string& key) -> std::string {
    auto it = f.metadata().find(key);
    if (it == f.metadata().end())
      throw RuntimeError(path + ": not an ohprl checkpoint (no '" + key + "')");
    return it->second;
  };
  if (meta("format") != kCheckpointFormat) throw RuntimeError(path + ": not an ohprl checkpoint");
  if (meta("version") != std::to_string(kCheckpointVersion)) {
    throw RuntimeError(path + ": checkpoint version " + meta("version") + ", this ohprl reads " +
                       std::to_string(kCheckpointVersion));
  }
  if (!world.has<PolicySnapshot>() || !world.has<ActorNetwork>()) {
    throw RuntimeError(path + ": this pipeline has no learner (learner_setup) to load it into");
  }
  const LearnerConfig& config = world.resource<PolicySnapshot>().config;
  if (meta("learner") != describe(config)) {
    throw RuntimeError(path + ": saved from a learner with " + meta("learner") +
                       ", this pipeline's has " + describe(config));
  }
  // a checkpoint before this key existed has none: its sizes are still checked below
  const auto layout = f.metadata().find("observation_layout");
  if (layout != f.metadata().end() && world.has<ObservationLayout>()) {
    const std::string here = describe_layout(world.resource<ObservationLayout>());
    if (layout->second != here) {
      throw RuntimeError(path + ": trained on observations [" + layout->second +
                         "], but this pipeline observes [" + here + "]");
    }
  }
  // stage everything, then commit: a bad file leaves the world as it was
  std::vector<std::function<void()>> commit;
  for (const OptimizerGroup& g : optimizer_groups(world)) {
    nn::Parameters<float>& p = *g.params;
    nn::Adam<float>& adam = *g.optimizer;
    auto values = std::make_shared<std::vector<float>>(),
         m = std::make_shared<std::vector<float>>(), v = std::make_shared<std::vector<float>>();
    read_blocks(f, g.name, p, *values);
    read_blocks(f, std::string(g.name) + ".adam_m", p, *m);
    read_blocks(f, std::string(g.name) + ".adam_v", p, *v);
    const std::vector<std::int64_t> counts = f.i64(std::string(g.name) + ".adam_counts", 2);
    commit.push_back([&p, &adam, values, m, v, counts] {
      p.values().assign(values->begin(), values->end());
      adam.first_moment().assign(m->begin(), m->end());
      adam.second_moment().assign(v->begin(), v->end());
      adam.set_counts(counts[0], counts[1]);
    });
  }
  for (const TargetGroup& g : target_groups(world)) {
    auto values = std::make_shared<std::vector<float>>();
    read_blocks(f, g.name, *g.params, *values);
    nn::Parameters<float>* params = g.params;
    commit.push_back([params, values] { params->values().assign(values->begin(), values->end()); });
  }
  if (world.has<ImitationPolicy>()) {
    ImitationPolicy& p = world.resource<ImitationPolicy>();
    const std::vector<std::int64_t> c = f.i64("imitation.counters", 3);
    commit.push_back([&p, c] {
      p.trained_at = static_cast<std::uint64_t>(c[0]);
      p.steps = c[1];
      p.skipped = c[2];
    });
  }
  const std::vector<std::int64_t> totals = f.i64("learner.counters", 3);
  const Counters counters = counters_of(world);
  std::vector<std::int64_t> skipped(counters.skipped.size(), 0);
  if (f.has("learner.skipped")) {
    skipped = f.i64("learner.skipped", counters.skipped.size());
  } else {
    skipped[0] = totals[2];  // a file from before the learner's split: the total, on the critic
  }
  commit.push_back([counters, totals, skipped] {
    if (counters.iterations != nullptr) *counters.iterations = totals[0];
    if (counters.critic_updates != nullptr) *counters.critic_updates = totals[1];
    for (std::size_t i = 0; i < skipped.size(); ++i) {
      if (counters.skipped[i] != nullptr) *counters.skipped[i] = skipped[i];
    }
  });
  if (world.has<ActorGradient>()) {
    ActorGradient& gradient = world.resource<ActorGradient>();
    commit.push_back([&gradient] {
      std::fill(gradient.values.begin(), gradient.values.end(), 0.0f);
      gradient.state = ActorGradient::State::empty;
      gradient.kept.tapes = nullptr;
    });
  }
  if (world.has<OnlineBuffer>())
    commit.push_back(read_ring(f, "online", world.resource<OnlineBuffer>().ring));
  if (world.has<PreferenceBuffer>()) {
    commit.push_back(read_ring(f, "preference", world.resource<PreferenceBuffer>().ring));
  }
  if (world.has<PolicySnapshot>() && f.has("snapshot.actor")) {
    auto values = std::make_shared<std::vector<float>>(
        f.f32("snapshot.actor", world.resource<ActorNetwork>().params.size()));
    const std::int64_t version = f.i64("snapshot.version", 1)[0];
    PolicySnapshot& s = world.resource<PolicySnapshot>();
    commit.push_back([&s, values, version] {
      s.actor_values.assign(values->begin(), values->end());
      s.version = version;
    });
  }
  if (world.has<EpisodeLog>() && f.has("episodes/return")) {
    commit.push_back(read_episodes(f, world.resource<EpisodeLog>()));
  }
  if (world.has<LearnerLog>() && f.has("learner_log/stats")) {  // older checkpoints lack it
    commit.push_back(read_learner_log(f, world.resource<LearnerLog>()));
  }
  const std::int64_t tick = f.i64("world.tick", 1)[0];
  // a single-schedule run steps its learner on the main timeline
  const std::int64_t learner_tick =
      f.has("world.learner_tick") ? f.i64("world.learner_tick", 1)[0] : tick;
  if (tick < 0 || learner_tick < 0) throw RuntimeError(path + ": a negative tick");
  for (auto& apply : commit) apply();
  continue_episode_numbers(world);
  world.set_tick(static_cast<std::uint64_t>(tick));
  world.set_tick(static_cast<std::uint64_t>(learner_tick), Timeline::learner);
}

}  // namespace ohprl::learn

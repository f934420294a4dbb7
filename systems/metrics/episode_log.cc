#include "systems/metrics/episode_log.h"

#include "components/episode.h"
#include "components/operator.h"
#include "components/reward.h"
#include "components/task.h"
#include "engine/core/run_control.h"
#include "engine/core/system_context.h"

namespace ohprl {

static_assert(std::tuple_size_v<decltype(EpisodeRecord::takeovers_by_kind)> == kTakeoverKinds);

void EpisodeLogger::declare_extra(Declaration& d) const {
  if (params_.task_events) d.read<TaskStatus>();
  if (params_.interventions) d.read<Intervention>().write<EpisodeInterventions>();
  if (params_.reward_classifier) d.read<RewardVerdict>();
}

void EpisodeLogger::prepare(SystemContext& context) const {
  context.write<EpisodeLog>().records.reserve(static_cast<std::size_t>(params_.reserve));
}

void EpisodeLogger::run(SystemContext& context, const View& data) const {
  const auto outcomes = data.get<StepOutcome>();
  const auto clocks = data.get<EpisodeClock>();
  EpisodeLog& log = data.get<EpisodeLog>();
  const Span<const TaskStatus> statuses =
      params_.task_events ? context.read<TaskStatus>() : Span<const TaskStatus>();
  // entity order, on one thread: the log's order is part of the run's result
  for (Entity e = 0; e < context.entities(); ++e) {
    EpisodeInterventions* counts = nullptr;
    if (params_.interventions) {
      counts = &context.write<EpisodeInterventions>()[e];
      const Intervention& i = context.read<Intervention>()[e];
      counts->steps += i.takeover ? 1 : 0;
      counts->segments += i.segment_start ? 1 : 0;
      if (i.segment_start) {
        counts->unsafe += i.cause == TakeoverCause::unsafe ? 1 : 0;
        counts->imminent += i.cause == TakeoverCause::imminent ? 1 : 0;
        counts->stall += i.cause == TakeoverCause::stall ? 1 : 0;
        ++counts->by_kind[static_cast<std::size_t>(i.kind)];
      }
    }
    if (!outcomes[e].done()) continue;
    EpisodeRecord record{context.tick(),
                         e,
                         clocks[e].episode,
                         clocks[e].step,
                         clocks[e].episode_return,
                         outcomes[e].success,
                         statuses.empty() ? TaskEvent::none : statuses[e].event};
    if (counts != nullptr) {
      record.takeover_steps = counts->steps;
      record.takeover_segments = counts->segments;
      record.takeovers_unsafe = counts->unsafe;
      record.takeovers_imminent = counts->imminent;
      record.takeovers_stall = counts->stall;
      record.takeovers_by_kind = counts->by_kind;
      *counts = EpisodeInterventions{};
    }
    if (params_.reward_classifier) {
      const RewardVerdict& v = context.read<RewardVerdict>()[e];
      record.classifier_judged = true;
      record.true_success = v.detector_succeeded;
      record.reward_false_positives = v.false_positives;
      record.reward_false_negatives = v.false_negatives;
    }
    log.records.push_back(record);
    data.get<RunControl>().count_episode(e);  // for run.episodes
  }
}

}  // namespace ohprl

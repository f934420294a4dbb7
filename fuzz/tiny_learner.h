// The learner the checkpoint target loads into and make_fuzz_seeds writes its seed checkpoint
// from: OHP-RL's whole learner at the smallest sizes, so a seed is a few kilobytes and a
// mutation reaches every tensor check quickly.
#pragma once

namespace ohprl::fuzz {

inline constexpr const char* kTinyLearnerPipeline =
    "run: {entities: 0, ticks: 1, seed: 9}\n"
    "systems:\n"
    "  - {name: setup, type: learner_setup, params: {observation_size: 3, action_size: 2,\n"
    "     hidden: [4, 4], seed: 4}}\n"
    "  - {name: buffers, type: replay_buffers, params: {observation_size: 3, action_size: 2,\n"
    "     online_capacity: 8, preference_capacity: 8}}\n"
    "  - {name: sample, type: replay_sample, params: {batch_size: 4, batches: 1}}\n"
    "  - {name: base, type: base_rl_update}\n"
    "  - {name: online_gate, type: online_gate_update}\n"
    "  - {name: preference_gate, type: preference_gate_update}\n"
    "  - {name: guided, type: gate_guided_actor_update}\n"
    "  - {name: actor_step, type: actor_step}\n"
    "  - {name: publish, type: policy_publish, period: 10}\n";

inline constexpr int kTinyObservationSize = 3;
inline constexpr int kTinyActionSize = 2;

}  // namespace ohprl::fuzz

# OHP-RL training, shared by the three tasks (pipelines/<task>.yaml include a task file and this).
# One tick is one environment step followed by one learner iteration (sync mode: bit-for-bit
# reproducible from the seed): the learned policy acts, the simulated operator watches through
# the unsafe check and takes over, the arbiter executes and records a_p / a_w, the recorder
# routes transitions to D_online and D_p, then the learner's systems (pipelines/learn) update
# and publish. Settings follow the paper where it gives them, HIL-SERL elsewhere.
include: ../learn/ohp_learner.yaml
run:
  entities: 1
  ticks: 30000
  policy: learned
  training: sync
  updates_per_step: 2        # learner iterations per environment step (HIL-SERL's UTD is higher)
  steps_per_second: 0
policies:
  learned:
    type: learned_policy
    params: {mode: sample}
systems:
  - name: operator
    type: simulated_operator
    after: [unsafe_check, reference]
    params: {mode: trajectory, reaction_delay: 2, min_segment: 3, max_segment: 20,
             agreement: 0.7, stall_steps: 10}
  - name: arbiter
    params: {operator: true}
  - name: log
    params: {interventions: true}
  - name: recorder
    type: transition_recorder
    before: [reset]
  - name: learner                        # sizes from the task's observation layout and from
    params: {observation_size: 0, action_size: 0}   # the dimensions its arbiter leaves free
  - name: buffers
    params: {observation_size: 0, action_size: 0, online_capacity: 200000,
             preference_capacity: 200000}
  - name: sample
    params: {start_after: 256}

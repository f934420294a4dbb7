# OHP-RL training, shared by the three tasks (pipelines/<task>.yaml include a task file and this).
# One tick is one environment step followed by one learner iteration (sync mode: bit-for-bit
# reproducible from the seed): the learned policy acts, the simulated operator watches through
# the unsafe check and takes over, the arbiter executes and records a_p / a_w, the recorder
# routes transitions to D_online and D_p, then the learner's systems (pipelines/learn) update
# and publish. Settings follow the paper where it gives them, HIL-SERL elsewhere.
include: ../learn/ohp_learner.yaml
# the learning rule: pipelines/methods/<method>.yaml patches the learner (ohprl methods lists
# them; --method NAME picks another)
method: ohp_rl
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
    # it reacts to the unsafe check's one-step prediction (the gripper in the unsafe region now
    # or after the next step) and to stalls, not to its three-step extrapolation, which fired
    # during presses that were going right (docs/performance.md, "Settings chosen by measurement")
    params: {mode: trajectory, reaction_delay: 2, min_segment: 3, max_segment: 20,
             agreement: 0.7, stall_steps: 10, on_imminent: false}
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
  - {name: learner_log, type: learner_log, params: {every: 100}}   # learner.csv
modes:
  # `ohprl eval`: the policy's mean action, nobody taking over, nothing recorded or learned (the
  # learner's networks stay: the checkpoint loads into them)
  evaluate:
    policies:
      learned: {params: {mode: mean}}
    systems:
      - {name: operator, enabled: false}
      - {name: reference, enabled: false}
      - {name: recorder, enabled: false}
      - {name: buffers, enabled: false}
      - {name: sample, enabled: false}
      - {name: base, enabled: false}
      - {name: online_gate, enabled: false}
      - {name: preference_gate, enabled: false}
      - {name: guided, enabled: false}
      - {name: actor_step, enabled: false}
      - {name: publish, enabled: false}
      - {name: learner_log, enabled: false}
      - {name: arbiter, params: {operator: false}}
      - {name: log, params: {interventions: false}}
  # demonstrations (base/arm.yaml's mode): nobody takes over, nothing learns
  demonstrate: {extends: [evaluate]}
  # the operator alone (`ohprl run PIPELINE --mode operator_alone --episodes 100`): it drives
  # every step, in segments of max_segment steps each drawn as in training (a wrong strategy with
  # wrong_prob), nothing learns; its success is the operator's own quality (docs/operators.md)
  operator_alone:
    extends: [evaluate]
    run: {policy: expert}
    systems:
      - {name: operator, enabled: true, params: {drive: true}}
      - {name: reference, enabled: true}
      - {name: arbiter, params: {operator: true}}
      - {name: log, params: {interventions: true}}

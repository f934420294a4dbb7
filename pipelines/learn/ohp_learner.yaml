# The learner half of OHP-RL (../shared/paper/ohp-rl.tex, Algorithm 1), with HIL-SERL's settings
# where the paper gives none: MLPs of 256x256 with LayerNorm and tanh, an ensemble of 2 critics,
# Adam at 3e-4, alpha from 0.01 toward -|A|/2, Polyak 0.005, gamma 0.97, batches of 256 drawn
# 128 + 128 from D_online and D_p, 2 critic updates per actor update. One tick is one learner
# iteration. Training pipelines (issue 6) include this beside an acting pipeline, which fills the
# buffers and reads the published policy.
run:
  entities: 0
  ticks: 1000
  seed: 0
  executor: serial
  workers: 1
systems:
  - name: learner
    type: learner_setup
    params:
      observation_size: 27         # the benchmarks' reference size; a training pipeline sets 0
      action_size: 7
      hidden: [256, 256]
      layer_norm: true
      critics: 2
      actor_learning_rate: 3.0e-4
      critic_learning_rate: 3.0e-4
      gate_learning_rate: 3.0e-4
      temperature_learning_rate: 3.0e-4
      initial_temperature: 0.01
  - name: buffers
    type: replay_buffers
    params: {online_capacity: 200000, preference_capacity: 200000, observation_size: 27}
  - name: sample
    type: replay_sample
    params: {batch_size: 256, online_fraction: 0.5, batches: 2}
  - name: base
    type: base_rl_update
    # the target entropy is -2 per dimension (HIL-SERL: -0.5, at which the temperature climbs
    # against the preference term); the entropy term stays in the backup, as in the paper's
    # equation (docs/performance.md, "Settings chosen by measurement")
    params: {gamma: 0.97, tau: 0.005, backup_entropy: true, target_entropy_per_dimension: -2.0}
  - {name: online_gate, type: online_gate_update}
  - {name: preference_gate, type: preference_gate_update}
  - name: guided
    type: gate_guided_actor_update
    # the preference term's weight; the paper gives no value (why 20: docs/performance.md,
    # "Settings chosen by measurement")
    params: {lambda_pref: 20.0}
  - {name: actor_step, type: actor_step}   # one step on the sum of base's and guided's terms
  - {name: publish, type: policy_publish, period: 10}

# OHP-RL on Press Bell rewarded by a learned success classifier instead of the simulator's
# detector, as on a real arm (the paper's and HIL-SERL's reward). The detector still runs: it ends
# episodes on failures and at the time limit, and scores the classifier (false positives and
# negatives per episode in metrics.csv). The workflow (README, "Reward classifier"):
#   ohprl record-rewards pipelines/press_bell_classifier.yaml --policy noisy_expert \
#       --episodes 400 --out labels.safetensors
#   ohprl reward-classifier train labels.safetensors --out models/press_bell_reward.safetensors
#   ohprl train pipelines/press_bell_classifier.yaml
include: press_bell.yaml
description: "OHP-RL on Press Bell, rewarded by a learned success classifier"
policies:
  noisy_expert:             # the labelling run's demonstrator: its near misses are the negatives
    type: press_bell_expert
    params: {hover_height: 0.16, press_depth: 0.012, align_tolerance: 0.006, gain: 0.6,
             action_noise: 0.004}
systems:
  # what tells a press, as a camera crop on the bell would (HIL-SERL crops its classifier's
  # images to the task's region): the button as seen on the bell, and the push felt at the wrist;
  # never the detector's flag nor the button joint's travel (why these two: docs/performance.md,
  # "Settings chosen by measurement")
  - name: reward_features
    type: reward_features
    after: [physics]
    params:
      source: sensors
      features: [flange_force, object1_in_object0]
  - name: reward_classifier
    type: reward_classifier
    after: [judge, reward_features]
    params: {model: models/press_bell_reward.safetensors, reward: classifier, consecutive: 1}
  - name: log
    params: {reward_classifier: true}
modes:
  # success as the task's detector sees it; the classifier still watches and is scored
  evaluate:
    systems:
      - {name: reward_classifier, params: {reward: ground_truth}}
  # `ohprl record-rewards`: every step's reward features with the detector's success, nobody
  # taking over, nothing learned; never the classifier's own verdict (a pipeline with a person
  # at a SpaceMouse adds `label_by_operator`, whose recorder has label: operator)
  label:
    extends: [evaluate]
    systems:
      - {name: reward_classifier, enabled: false}
      - {name: log, params: {reward_classifier: false}}
      - {name: labels, type: reward_label_recorder, params: {label: detector}}

# OHP-RL on Press Bell from images, rewarded by an image success classifier, as the paper's: the
# classifier reads the same frozen encoder's keypoints of the three cameras (reward_features
# source `images`), never the simulator's state; the detector still ends episodes on failures and
# the time limit, and scores the classifier. The workflow (README, "Vision"):
#   ohprl record-rewards pipelines/press_bell_vision_classifier.yaml --policy noisy_expert \
#       --episodes 400 --out vision_labels.safetensors
#   ohprl reward-classifier train vision_labels.safetensors \
#       --out models/press_bell_vision_reward.safetensors
#   ohprl train pipelines/press_bell_vision_classifier.yaml
include: press_bell_vision.yaml
description: "OHP-RL on Press Bell from images, rewarded by an image success classifier"
policies:
  noisy_expert:             # the labelling run's demonstrator: its near misses are the negatives
    type: press_bell_expert
    params: {hover_height: 0.16, press_depth: 0.012, align_tolerance: 0.006, gain: 0.6,
             action_noise: 0.004}
systems:
  - name: reward_features
    type: reward_features
    after: [encoder]
    params: {source: images, features: [wrist, front, side]}
  - name: reward_classifier
    type: reward_classifier
    after: [judge, reward_features]
    params: {model: models/press_bell_vision_reward.safetensors, reward: classifier,
             consecutive: 1}
  - name: log
    params: {reward_classifier: true}
modes:
  evaluate:
    systems:
      - {name: reward_classifier, params: {reward: ground_truth}}
  label:
    extends: [evaluate]
    systems:
      - {name: reward_classifier, enabled: false}
      - {name: log, params: {reward_classifier: false}}
      - {name: labels, type: reward_label_recorder, params: {label: detector}}
  encoder_frames:
    systems:
      - {name: reward_features, enabled: false}
      - {name: reward_classifier, enabled: false}
      - {name: log, params: {reward_classifier: false}}

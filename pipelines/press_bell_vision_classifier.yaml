# OHP-RL on Press Bell from images, rewarded by an image success classifier, as the paper's: the
# classifier reads the same frozen encoder's keypoints of the three cameras (reward_features
# source `images`), never the simulator's state; the detector still ends episodes on failures and
# the time limit, and scores the classifier. The workflow (README, "Vision"):
#   ohprl record-rewards pipelines/press_bell_vision_classifier.yaml --policy noisy_expert \
#       --episodes 1500 --seed 5 --out vision_labels.safetensors
#   ohprl reward-classifier train vision_labels.safetensors \
#       --settings models/press_bell_reward_training.yaml \
#       --out models/press_bell_vision_reward.safetensors
#   ohprl train pipelines/press_bell_vision_classifier.yaml
# Its encoder also learned the button's travel in the bell (models/press_bell_encoder_button.
# report.yaml): with the policy's encoder the classifier held out 83% precision and 81% recall,
# with this one 90% and 86% (93% and 87% on 300 episodes of another seed), short of the 98% and
# 95% of the classifier on the simulator's state (README, "Vision").
include: press_bell_vision.yaml
description: "OHP-RL on Press Bell from images, rewarded by an image success classifier"
policies:
  noisy_expert:             # the labelling run's demonstrator: its near misses are the negatives
    type: press_bell_expert
    params: {hover_height: 0.16, press_depth: 0.012, align_tolerance: 0.006, gain: 0.6,
             action_noise: 0.004}
systems:
  - name: encoder
    params: {encoder: models/press_bell_encoder_button.safetensors}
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

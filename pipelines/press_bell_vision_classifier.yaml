# OHP-RL on Press Bell from images, rewarded by an image success classifier, as the paper's: the
# classifier reads a frozen encoder's view of the fingertips camera (reward_features source
# `images`), never the simulator's state; the detector still ends episodes on failures and the
# time limit, and scores the classifier. The fourth camera, `fingertips`, looks at the gripper's
# fingertips from beside the wrist camera (which sees the TCP only past its picture's edge): a
# press under the fingers is in its view, drawn at 256 x 256 and reduced to 64 x 64 by pixel
# area, so that a millimetre of travel shades an edge. The classifier's encoder is its own
# (reward_features' `encoder`; the policy keeps the four cameras' keypoints of
# press_bell_encoder_fingertips): trained on the fingertips pictures alone to see the button's
# travel, half of each batch from presses past 4 mm (its press_frames mode below), and the
# classifier reads what its head predicts (`labels`). The workflow (README, "Vision"):
#   ohprl encoder train pipelines/press_bell_vision_classifier.yaml --mode press_frames \
#       --policy noisy_expert --seed 7 --steps 45000 --epochs 8 --map-grid 4 \
#       --focus 'object1_in_object0[2]:5.0:6.55' --out models/press_bell_press_encoder.safetensors
#   ohprl record-rewards pipelines/press_bell_vision_classifier.yaml --policy noisy_expert \
#       --episodes 1500 --seed 5 --out vision_labels.safetensors
#   ohprl reward-classifier train vision_labels.safetensors \
#       --settings models/press_bell_reward_training.yaml \
#       --out models/press_bell_vision_reward.safetensors
#   ohprl train pipelines/press_bell_vision_classifier.yaml
# Measured (README, "Vision"; docs/vision-notes.md): see there.
include: press_bell_vision.yaml
description: "OHP-RL on Press Bell from images, rewarded by an image success classifier"
policies:
  noisy_expert:             # the labelling run's demonstrator: its near misses are the negatives
    type: press_bell_expert
    params: {hover_height: 0.16, press_depth: 0.012, align_tolerance: 0.006, gain: 0.6,
             action_noise: 0.004}
systems:
  - name: cameras
    params:
      cameras: [wrist, front, side, fingertips]
      per_camera: [{camera: fingertips, render_width: 256, render_height: 256}]
  - name: encoder
    params: {encoder: models/press_bell_encoder_fingertips.safetensors}
  - name: reward_features
    type: reward_features
    after: [encoder]
    params: {source: images, features: [fingertips], labels: true,
             encoder: models/press_bell_press_encoder.safetensors}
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
      - name: observation
        params:
          features: [tcp_position, object0_position, object1_from_tcp, object1_in_object0]
          scales: [1, 1, 10, 100]
      - {name: reward_features, enabled: false}
      - {name: reward_classifier, enabled: false}
      - {name: log, params: {reward_classifier: false}}
  # the classifier's own encoder (reward_features' encoder): the fingertips camera alone, its
  # only label the button's place in the bell, in the bell's frame (its travel), so that its
  # keypoints and maps' cell means learn the press's last millimetre
  press_frames:
    extends: [encoder_frames]
    systems:
      - {name: cameras, params: {cameras: [fingertips]}}
      - name: observation
        params: {features: [tcp_position, object1_in_object0], scales: [1, 100]}

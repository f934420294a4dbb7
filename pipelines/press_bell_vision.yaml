# OHP-RL on Press Bell from images and proprioception, as on a real arm: the wrist, front and
# side cameras at 64x64 through ohprl's own frozen encoder (32 keypoints a camera, trained on
# this task's simulator labels by the command below), the TCP's position and the wrist's force;
# never the bell's or the button's state (the observation builder refuses object and goal
# features beside image_features). The simulator's detector still judges success and resets.
#   ohprl encoder train pipelines/press_bell_vision.yaml --policy frames_expert \
#       --steps 6000 --out models/press_bell_encoder.safetensors
#   ohprl train pipelines/press_bell_vision.yaml
include: press_bell.yaml
description: "OHP-RL on Press Bell from three camera views and proprioception"
policies:
  # the encoder's frames: the expert's pressing, and near it, for every bell the reset places
  frames_expert:
    type: press_bell_expert
    params: {hover_height: 0.16, press_depth: 0.012, align_tolerance: 0.006, gain: 0.6,
             action_noise: 0.01}
systems:
  - name: cameras
    type: rgb_camera
    after: [physics]
    before: [observation]
    params: {cameras: [wrist, front, side], width: 64, height: 64}
  - name: encoder
    type: image_encoder
    after: [cameras]
    before: [observation]
    params: {encoder: models/press_bell_encoder.safetensors}
  - name: observation
    params:
      features: [tcp_position, flange_force, image_features]
      scales: [1, 0.05, 1]
modes:
  # `ohprl encoder train`: the cameras and, as labels, what the state pipeline observes of the
  # bell and its button; nobody takes over, nothing learns, no encoder yet
  encoder_frames:
    extends: [evaluate]
    systems:
      - {name: encoder, enabled: false}
      - {name: frames, type: encoder_frame_recorder}  # each step as it left the scene
      - name: observation
        params:
          features: [tcp_position, object0_position, object1_from_tcp]
          scales: [1, 1, 10]

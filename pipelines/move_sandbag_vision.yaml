# OHP-RL on Move Sand Bag from images and proprioception: the wrist, front and side cameras at
# 64x64 through ohprl's own frozen encoder (trained on this task's simulator labels: the bag's
# place and turn, the bin's place), the TCP's pose, the fingers' opening and the wrist's force;
# never the bag's state nor the bin's coordinates.
#   ohprl encoder train pipelines/move_sandbag_vision.yaml --policy expert \
#       --steps 6000 --out models/move_sandbag_encoder.safetensors
#   ohprl train pipelines/move_sandbag_vision.yaml
include: move_sandbag.yaml
description: "OHP-RL on Move Sand Bag from three camera views and proprioception"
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
    params: {encoder: models/move_sandbag_encoder.safetensors}
  - name: observation
    params:
      features: [tcp_position, tcp_orientation, gripper_width, flange_force, image_features]
      scales: [1, 1, 1, 0.05, 1]
modes:
  # `ohprl encoder train`: the cameras and, as labels, what the state pipeline observes of the
  # bag and the bin; nobody takes over, nothing learns, no encoder yet
  encoder_frames:
    extends: [evaluate]
    systems:
      - {name: encoder, enabled: false}
      - {name: frames, type: encoder_frame_recorder}  # each step as it left the scene
      - name: observation
        params:
          features: [tcp_position, object0_position, object0_orientation, goal_position,
                     object0_from_tcp, goal_from_tcp]
          scales: [1, 1, 1, 1, 10, 10]

# OHP-RL on Push Ball from images and proprioception: the wrist, front and side cameras at 64x64
# through ohprl's own frozen encoder (trained on this task's simulator labels: the ball's and the
# goal zone's places), the TCP's position and the wrist's force; never the ball's state nor the
# goal's coordinates (the goal zone is a disc on the table the cameras see).
#   ohprl encoder train pipelines/push_ball_vision.yaml --policy expert \
#       --steps 6000 --out models/push_ball_encoder.safetensors
#   ohprl train pipelines/push_ball_vision.yaml
include: push_ball.yaml
description: "OHP-RL on Push Ball from three camera views and proprioception"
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
    params: {encoder: models/push_ball_encoder.safetensors}
  - name: observation
    params:
      features: [tcp_position, flange_force, image_features]
      scales: [1, 0.05, 1]
modes:
  # `ohprl encoder train`: the cameras and, as labels, what the state pipeline observes of the
  # ball and the goal; nobody takes over, nothing learns, no encoder yet
  encoder_frames:
    extends: [evaluate]
    systems:
      - {name: encoder, enabled: false}
      - {name: frames, type: encoder_frame_recorder}  # each step as it left the scene
      - name: observation
        params:
          features: [tcp_position, object0_position, goal_position, object0_from_tcp,
                     goal_from_tcp]
          scales: [1, 1, 1, 10, 10]

# How models/push_ball_encoder.safetensors was trained (ohprl encoder train pipelines/push_ball_vision.yaml --policy expert --steps 6000 --epochs 20 --out ...), and what it measured
encoder: push_ball_encoder@b9fd3dd8
architecture: "3x64x64 16k5s2p2r 32k3s2p1r 32k3s1p1 t1"
pipeline: pipelines/push_ball_vision.yaml
mode: encoder_frames
# run.policy = expert
steps: 6000
samples: 6001
training_samples: 5101
holdout_samples: 900
epochs: 20
batch: 32
learning_rate: 0.001
random_shift: 4
seed: 0
seconds: 505.2
epoch_loss: [0.5246, 0.2443, 0.1834, 0.1590, 0.1467, 0.1355, 0.1292, 0.1224, 0.1198, 0.1155, 0.1119, 0.1090, 0.1070, 0.1049, 0.1048, 0.1024, 0.1013, 0.1000, 0.0990, 0.0971]
holdout_mean_r2: 0.9029
holdout:
  - {label: "object0_position[0]", r2: 0.9626, rmse: 0.0097}
  - {label: "object0_position[1]", r2: 0.9807, rmse: 0.0105}
  - {label: "object0_position[2]", r2: 0.1251, rmse: 0.0002}
  - {label: "goal_position[0]", r2: 0.9831, rmse: 0.0115}
  - {label: "goal_position[1]", r2: 0.9888, rmse: 0.0131}
  - {label: "goal_position[2]", r2: 0.0000, rmse: 0.0000, constant: true}
  - {label: "object0_from_tcp[0]", r2: 0.9836, rmse: 0.0758}
  - {label: "object0_from_tcp[1]", r2: 0.9641, rmse: 0.0833}
  - {label: "object0_from_tcp[2]", r2: 0.9914, rmse: 0.1268}
  - {label: "goal_from_tcp[0]", r2: 0.9827, rmse: 0.1437}
  - {label: "goal_from_tcp[1]", r2: 0.9790, rmse: 0.1912}
  - {label: "goal_from_tcp[2]", r2: 0.9907, rmse: 0.1314}

# How models/move_sandbag_encoder.safetensors was trained (ohprl encoder train pipelines/move_sandbag_vision.yaml --policy expert --steps 6000 --epochs 20 --out ...), and what it measured
encoder: move_sandbag_encoder@7174ec99
architecture: "3x64x64 16k5s2p2r 32k3s2p1r 32k3s1p1 t1"
pipeline: pipelines/move_sandbag_vision.yaml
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
seconds: 939.1
epoch_loss: [0.6066, 0.3900, 0.2926, 0.2393, 0.2208, 0.2075, 0.1992, 0.1929, 0.1871, 0.1752, 0.1710, 0.1644, 0.1586, 0.1530, 0.1474, 0.1458, 0.1427, 0.1423, 0.1399, 0.1358]
holdout_mean_r2: 0.7840
holdout:
  - {label: "object0_position[0]", r2: 0.9475, rmse: 0.0110}
  - {label: "object0_position[1]", r2: 0.9830, rmse: 0.0166}
  - {label: "object0_position[2]", r2: 0.9707, rmse: 0.0091}
  - {label: "object0_orientation[0]", r2: -0.9177, rmse: 0.0138}
  - {label: "object0_orientation[1]", r2: 0.9522, rmse: 0.0290}
  - {label: "object0_orientation[2]", r2: 0.1845, rmse: 0.0129}
  - {label: "object0_orientation[3]", r2: 0.8234, rmse: 0.0445}
  - {label: "goal_position[0]", r2: 0.9676, rmse: 0.0085}
  - {label: "goal_position[1]", r2: 0.9691, rmse: 0.0043}
  - {label: "goal_position[2]", r2: 0.0000, rmse: 0.0000, constant: true}
  - {label: "object0_from_tcp[0]", r2: 0.9781, rmse: 0.0891}
  - {label: "object0_from_tcp[1]", r2: 0.9447, rmse: 0.0998}
  - {label: "object0_from_tcp[2]", r2: 0.9935, rmse: 0.1118}
  - {label: "goal_from_tcp[0]", r2: 0.9832, rmse: 0.0990}
  - {label: "goal_from_tcp[1]", r2: 0.9887, rmse: 0.1282}
  - {label: "goal_from_tcp[2]", r2: 0.9908, rmse: 0.1143}

# How models/press_bell_encoder.safetensors was trained (ohprl encoder train pipelines/press_bell_vision.yaml --policy frames_expert --steps 6000 --epochs 20 --out ...), and what it measured
encoder: press_bell_encoder@83db2d50
architecture: "3x64x64 16k5s2p2r 32k3s2p1r 32k3s1p1 t1"
pipeline: pipelines/press_bell_vision.yaml
mode: encoder_frames
# run.policy = frames_expert
steps: 6000
samples: 6001
training_samples: 5101
holdout_samples: 900
epochs: 20
batch: 32
learning_rate: 0.001
random_shift: 4
seed: 0
seconds: 516.5
epoch_loss: [0.5120, 0.1963, 0.1355, 0.1123, 0.0985, 0.0969, 0.0873, 0.0825, 0.0790, 0.0762, 0.0720, 0.0706, 0.0675, 0.0675, 0.0671, 0.0697, 0.0641, 0.0645, 0.0635, 0.0620]
holdout_mean_r2: 0.9336
holdout:
  - {label: "object0_position[0]", r2: 0.9600, rmse: 0.0082}
  - {label: "object0_position[1]", r2: 0.9913, rmse: 0.0078}
  - {label: "object0_position[2]", r2: 0.6847, rmse: 0.0009}
  - {label: "object1_from_tcp[0]", r2: 0.9922, rmse: 0.0674}
  - {label: "object1_from_tcp[1]", r2: 0.9774, rmse: 0.0490}
  - {label: "object1_from_tcp[2]", r2: 0.9957, rmse: 0.0767}

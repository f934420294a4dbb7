# How models/press_bell_press_encoder.safetensors was trained (ohprl encoder train), and what it measured
encoder: press_bell_press_encoder@88c9e711
architecture: "3x64x64 16k5s2p2r 32k3s2p1r 32k3s1p1 t1"
pipeline: pipelines/press_bell_vision_classifier.yaml
mode: press_frames
# run.policy = noisy_expert
# run.seed = 7
# systems.cameras.params.per_camera = [{camera: fingertips, render_width: 256, render_height: 256}]
steps: 45000
samples: 45000
training_samples: 38250
holdout_samples: 6750
epochs: 8
batch: 32
learning_rate: 0.001
random_shift: 4
map_grid: 4
focus: {label: "object1_in_object0[2]", from: 5, to: 6.55}
seed: 0
seconds: 505.0
epoch_loss: [0.2471, 0.0508, 0.0349, 0.0297, 0.0248, 0.0228, 0.0218, 0.0188]
holdout_mean_r2: 0.9885
holdout:
  - {label: "object1_in_object0[0]", r2: -0.0000, rmse: 0.0000, constant: true}
  - {label: "object1_in_object0[1]", r2: -0.0001, rmse: 0.0000, constant: true}
  - {label: "object1_in_object0[2]", r2: 0.9885, rmse: 0.0221}

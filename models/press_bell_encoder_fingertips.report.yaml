# How models/press_bell_encoder_fingertips.safetensors was trained (ohprl encoder train pipelines/press_bell_vision_classifier.yaml --policy frames_expert --steps 6000 --epochs 20 --out ...), and what it measured
encoder: press_bell_encoder_fingertips@78222475
architecture: "3x64x64 16k5s2p2r 32k3s2p1r 32k3s1p1 t1"
pipeline: pipelines/press_bell_vision_classifier.yaml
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
seconds: 628.2
epoch_loss: [0.5371, 0.2123, 0.1449, 0.1224, 0.1087, 0.0943, 0.0907, 0.0775, 0.0728, 0.0672, 0.0614, 0.0586, 0.0540, 0.0492, 0.0476, 0.0467, 0.0439, 0.0394, 0.0402, 0.0396]
holdout_mean_r2: 0.9646
holdout:
  - {label: "object0_position[0]", r2: 0.9682, rmse: 0.0073}
  - {label: "object0_position[1]", r2: 0.9903, rmse: 0.0082}
  - {label: "object0_position[2]", r2: 0.9796, rmse: 0.0002}
  - {label: "object1_from_tcp[0]", r2: 0.9933, rmse: 0.0625}
  - {label: "object1_from_tcp[1]", r2: 0.9686, rmse: 0.0578}
  - {label: "object1_from_tcp[2]", r2: 0.9961, rmse: 0.0733}
  - {label: "object1_in_object0[0]", r2: -0.0004, rmse: 0.0000, constant: true}
  - {label: "object1_in_object0[1]", r2: -0.0022, rmse: 0.0000, constant: true}
  - {label: "object1_in_object0[2]", r2: 0.8562, rmse: 0.0333}

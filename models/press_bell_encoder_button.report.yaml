# How models/press_bell_encoder_button.safetensors was trained (ohprl encoder train pipelines/press_bell_vision.yaml --policy frames_expert --steps 6000 --epochs 20 --set 'systems.observation.params.features=[tcp_position,object0_position,object1_from_tcp,object1_in_object0]' --set 'systems.observation.params.scales=[1,1,10,100]' --out ...): the button's travel in the bell is a label too
encoder: press_bell_encoder_button@26399ec8
architecture: "3x64x64 16k5s2p2r 32k3s2p1r 32k3s1p1 t1"
pipeline: pipelines/press_bell_vision.yaml
mode: encoder_frames
# run.policy = frames_expert
# systems.observation.params.features = [tcp_position,object0_position,object1_from_tcp,object1_in_object0]
# systems.observation.params.scales = [1,1,10,100]
steps: 6000
samples: 6001
training_samples: 5101
holdout_samples: 900
epochs: 20
batch: 32
learning_rate: 0.001
random_shift: 4
seed: 0
seconds: 702.6
epoch_loss: [0.5724, 0.2767, 0.2212, 0.1969, 0.1852, 0.1639, 0.1584, 0.1503, 0.1470, 0.1403, 0.1347, 0.1261, 0.1222, 0.1184, 0.1133, 0.1133, 0.1110, 0.1077, 0.1025, 0.1002]
holdout_mean_r2: 0.8936
holdout:
  - {label: "object0_position[0]", r2: 0.9597, rmse: 0.0082}
  - {label: "object0_position[1]", r2: 0.9850, rmse: 0.0102}
  - {label: "object0_position[2]", r2: 0.7435, rmse: 0.0008}
  - {label: "object1_from_tcp[0]", r2: 0.9929, rmse: 0.0644}
  - {label: "object1_from_tcp[1]", r2: 0.9627, rmse: 0.0630}
  - {label: "object1_from_tcp[2]", r2: 0.9935, rmse: 0.0947}
  - {label: "object1_in_object0[0]", r2: -0.0004, rmse: 0.0000, constant: true}
  - {label: "object1_in_object0[1]", r2: -0.0022, rmse: 0.0000, constant: true}
  - {label: "object1_in_object0[2]", r2: 0.6182, rmse: 0.0542}

# A variant is a few lines: more exploration noise and noisier observations.
include: reach_base.yaml
systems:
  - name: policy
    params: {noise_std: 1.5}
  - name: observe
    params: {noise_std: 0.02}

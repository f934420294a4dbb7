# A fast, careless operator: quick to react but rough (shorter take-over times go with higher
# peak accelerations and more lane variability: Sekadakis & Yannis 2025; overshoot submovements
# are more frequent at high velocity: Hsieh, Liu & Newell 2017), lets the arm stall long, misses
# much as the session goes on, and often follows the wrong strategy. Values are [inference]
# from the notes' ranges (../shared/notes/operator-models.md §3); not tuned on any method.
description: "a fast, rough operator: 0.5 s reaction, 30% missed (+30%/h), long patience, 1.5 gain (overshoot), 0.4 proportional noise, 25% wrong strategy"
systems:
  - name: operator
    params:
      reaction_median_s: 0.5
      reaction_log_sd: 0.35
      miss_prob: 0.3
      fatigue_per_hour: 0.3
      patience_steps: 20
      correction_gain: 1.5
      noise_cv: 0.4
      perception_lag: 0
      wrong_prob: 0.25
      late_after_s: 1.5

# A person at a SpaceMouse watching the arm, each imperfection at the value the notes support
# (../shared/notes/operator-models.md, §2-3; [inference] marks a value the notes chose
# themselves where no study gives one). Not tuned on any method: the values were fixed before any
# training with them ran. The expert's fixed errors (3 mm noise, 5 mm rounding, 2 mm bias) stay.
description: "a watching person: 0.8 s log-normal reaction, 10% missed, patience, 0.7 gain, proportional noise, 0.1 s lag, 15% wrong strategy, 10% unneeded takeovers"
systems:
  - name: operator
    params:
      # reaction time: driver brake RT 0.70-0.75 s when expected, 1.25 s unexpected but common
      # (Green 2000); RTs are positively skewed and a log-normal fits (Ulrich & Miller 1993);
      # 0.8 s median for an arm being watched, log-sd 0.35 (notes K1)
      reaction_median_s: 0.8
      reaction_log_sd: 0.35
      # missed trouble: vigilance declines after about 30 min of monitoring (Mackworth 1948);
      # 10% missed, +10% an hour of the session (notes K2, [inference] values)
      miss_prob: 0.1
      fatigue_per_hour: 0.1
      # patience: HIL-SERL's operators let the policy explore 20-30 steps before intervening
      # (rail-berkeley/hil-serl docs/franka_walkthrough.md); 10 steps beyond the 10-step stall
      # (notes K3); danger is never tolerated
      patience_steps: 10
      # under-correction: online corrections covered about 65% of a cursor jump (42% in a
      # second condition; Veyrat-Masson, Briere & Proteau 2010); 0.7 (notes K4)
      correction_gain: 0.7
      # signal-dependent motor noise, SD proportional to the move (Harris & Wolpert 1998); 0.2
      # of the move beside the fixed 3 mm (notes K5, [inference] value)
      noise_cv: 0.2
      # perception lag: human labels degrade through perceived actuator lag (HG-DAgger,
      # Kelly et al. 2019); 1 step, 0.1 s (notes K6, [inference] value)
      perception_lag: 1
      # wrong strategy: B-Pref's "Mistake" teacher flips 10% of labels; robomimic's "worse"
      # operators; 15% of segments (notes' preset, K7)
      wrong_prob: 0.15
      # unneeded takeovers: people give unnecessary corrections to a competent robot
      # (arXiv 2501.03515) and HIL-SERL's operators sometimes cause a mistake on purpose; one in
      # ten episodes ([inference]: no study gives a rate; the notes' range is 0-0.5)
      unneeded_prob: 0.1
      unneeded_within: 50
      # late: begun later than a surprised driver's 1.5 s brake reaction (Green 2000)
      late_after_s: 1.5
# what only one task has
tasks:
  move_sandbag:
    systems:
      # several valid strategies, one drawn per episode: people grasp and place a little
      # differently each time; robomimic's multi-human data and the notes' preset (K8 = 2)
      - {name: reference, params: {strategies: 2}}

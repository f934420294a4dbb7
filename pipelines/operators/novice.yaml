# An inexperienced operator: slower, misses more, corrects less and less precisely, and follows
# the wrong strategy more often than the realistic one (novice teleoperators were slower, made
# more mistakes, moved less smoothly and compensated worse for the lack of depth perception:
# UKAEA, ICARCV 2024; ../shared/notes/operator-models.md §2). Each value is the realistic
# profile's moved toward the worse end of the notes' range ([inference]: no study gives a
# novice's numbers for each knob). Not tuned on any method. A novice *corrector* (a trained
# policy's checkpoint in place of the expert, RLIF's weak experts; the notes' K9) is the
# novice_reference system: pipelines/press_bell_novice.yaml.
description: "an inexperienced operator: 1.25 s reaction, 20% missed, 0.5 gain, noisier, 0.2 s lag, 30% wrong strategy, 20% unneeded takeovers"
systems:
  - name: operator
    params:
      # an unexpected but common signal: 1.25 s (Green 2000)
      reaction_median_s: 1.25
      reaction_log_sd: 0.35
      miss_prob: 0.2
      fatigue_per_hour: 0.2
      patience_steps: 5
      # the 42% condition of Veyrat-Masson et al. 2010
      correction_gain: 0.5
      noise_cv: 0.4
      perception_lag: 2
      wrong_prob: 0.3
      unneeded_prob: 0.2
      unneeded_within: 50
      late_after_s: 1.5

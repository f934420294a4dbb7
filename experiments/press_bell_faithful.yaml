# The Press Bell column again (issue 35), every method at its chosen settings: the baselines at
# their authors' settings with the tuning sweep's choice (experiments/baseline_sweep.yaml, on
# training seeds 0 and 1) written into their overlays, OHP-RL and its ablations at theirs, on
# training seeds no sweep used; the default (expert) operator, as docs/results/press_bell's
# column, whose shared-settings runs it is compared with. 27 cells of 15000 steps: about 2
# hours with --jobs 2 on this machine.
#   ohprl experiment run experiments/press_bell_faithful.yaml --out runs/press_bell_faithful --jobs 2
description: "Press Bell: the nine methods at their chosen settings, seeds 2-4"
tasks: [press_bell]
methods: [ohp_rl, hil_serl, silri, hg_dagger, haco, pvp_star, ohp_rl_fixed_beta, ohp_rl_off_target,
          ohp_rl_without_rl]
seeds: [2, 3, 4]
steps: 15000
eval_episodes: 50
eval_seed: 4242

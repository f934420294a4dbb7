# Press Bell with a novice corrector: the simulated operator's guide is a trained policy's
# checkpoint instead of the task's expert (novice_reference; RLIF's weak experts, the notes' K9).
# Make the novice first, a short training of your own, and measure it alone:
#   ohprl train pipelines/press_bell.yaml --ticks 2500 --seed 77 --out runs/press_bell_novice
#   ohprl eval runs/press_bell_novice --episodes 50 --seed 9200
# then train with it as the operator's guide, or let the operator drive alone:
#   ohprl train pipelines/press_bell_novice.yaml --ticks 15000 --out runs/pb-with-novice
#   ohprl run pipelines/press_bell_novice.yaml --mode operator_alone --episodes 50
# Another novice: --set systems.novice.params.checkpoint=RUN_DIR. docs/operators.md.
include: press_bell.yaml
description: "OHP-RL on Press Bell, the simulated operator guided by a novice policy's checkpoint"
systems:
  - {name: reference, enabled: false}
  - name: novice
    type: novice_reference
    params: {checkpoint: runs/press_bell_novice, mode: mean}
  - {name: operator, after: [unsafe_check, novice]}
modes:
  evaluate:
    systems:
      - {name: novice, enabled: false}
  operator_alone:
    systems:
      - {name: reference, enabled: false}
      - {name: novice, enabled: true}

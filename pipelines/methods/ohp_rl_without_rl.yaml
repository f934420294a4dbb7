# The paper's Without-RL ablation (Table II): the actor trained by the gated preference term
# alone, no -Q and no entropy term; the critic still trains, for the gate's target.
description: "OHP-RL, Without RL: the actor by the preference term alone; the critic only for the gate's target"
systems:
  - {name: base, params: {actor_term: false}}

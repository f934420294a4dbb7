# The consistent expert: the operator of pipelines/base/ohp.yaml as it is (every imperfection
# knob idle). It takes over 2 steps (0.2 s) after it notices trouble, gives the task expert's
# move rounded to 5 mm with a (2, -2, 0) mm bias and 3 mm noise, and follows the right strategy
# every time. Zero-mean, state-independent errors: cloning it is enough (docs/operators.md).
description: "today's consistent expert: 0.2 s reaction, the expert's move with 3 mm noise, 5 mm rounding, 2 mm bias"
systems: []

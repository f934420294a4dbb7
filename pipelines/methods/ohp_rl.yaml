# OHP-RL, the paper's method: pipelines/learn/ohp_learner.yaml as it is (every other method in
# this folder patches it). docs/methods.md compares them.
description: "OHP-RL: SAC on B_base plus the gated preference term; the gate toward sigma(Q(s,a_p) - Q(s,a~_w)) on D_p and toward 0 on D_online"
systems: []

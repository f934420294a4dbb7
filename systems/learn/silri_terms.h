// What SiLRI's actor and multiplier updates both compute on a batch's states: pi_E's mean and
// spread, the actor's mean, their distance, and the constraint's slack
// c(s) = ||mu_E(s) - mu(s)|| - sum_j sigma_E,j(s) - margin.
#pragma once

#include "components/baselines.h"

namespace ohprl::learn {

/// Fills m.expert_mean, m.expert_spread, m.actor_mean and m.slack (1 x B each but the means,
/// A x B) for the states `obs`.
void constraint_slack(const ImitationPolicy& expert, const ActorNetwork& actor,
                      const nn::Matrix<float>& obs, float margin, Multiplier& m);

/// lambda(s) = softplus(h(s)) for the states `obs`, into m.lambda (1 x B).
void multiplier_values(Multiplier& m, const nn::Matrix<float>& obs);

}  // namespace ohprl::learn

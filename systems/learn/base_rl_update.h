// @system base_rl_update
// OHP-RL's base RL update on B_base (online transitions plus the preferred transitions of D_p):
// one critic step per batch (the critic-to-actor ratio), each followed by the Polyak update of
// the target critics; then the actor's loss alpha log pi - Q on the last batch, kept in
// ActorGradient as its sample and d loss / d a (gate_guided_actor_update adds lambda_pref times
// its own there; actor_step differentiates the actor once and takes the step: the paper's
// combined loss in one step), and the temperature's step toward the target entropy. A
// non-finite loss or critic gradient skips that step, a non-finite d loss / d a the actor's;
// each is counted.
//
// The baselines (pipelines/methods/, docs/methods.md) set the terms they change: HACO a critic
// without rewards (reward_scale 0) with its proxy value term (proxy_weight) and the ensemble's
// min in the actor; PVP* its value alignment on takeover onsets (alignment_weight and _bound);
// SiLRI and Without-RL no actor term here (actor_term false), SiLRI a backup from its target
// actor with fixed noise (backup: target_actor).
#pragma once

#include <string>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class BaseRlUpdate final : public TypedSystem<Phase::update, const LearnerBatch, const ActorNetwork,
                                              CriticNetworks, ActorGradient, Temperature> {
 public:
  struct Params {
    double gamma = 0.97;
    double tau = 0.005;
    bool backup_entropy = true;
    double target_entropy_per_dimension = -0.5;
    bool actor_term = true;
    std::string actor_q = "mean";
    double reward_scale = 1.0;
    double proxy_weight = 0.0;
    double alignment_weight = 0.0;
    double alignment_bound = 0.1;
    std::string alignment_mean = "onsets";
    std::string backup = "policy";
    double backup_sigma = 0.05;
    template <class V>
    void visit(V& v) {
      v("gamma", gamma, Spec("discount (HIL-SERL 0.97)").range(0, 1));
      v("tau", tau, Spec("Polyak rate of the target critics").range(0, 1));
      v("backup_entropy", backup_entropy,
        Spec("-alpha log pi in the Bellman target (the paper's equation; HIL-SERL: false)"));
      v("target_entropy_per_dimension", target_entropy_per_dimension,
        Spec("target entropy / |A| (HIL-SERL: -1/2)"));
      v("actor_term", actor_term,
        Spec("add alpha log pi - Q to the actor's gradient and tune the temperature (false: the "
             "critic alone, Without-RL and SiLRI)"));
      v("actor_q", actor_q,
        Spec("the critics' value in the actor's term: their mean (HIL-SERL) or min (HACO)")
            .one_of({"mean", "min"}));
      v("reward_scale", reward_scale,
        Spec("the environment reward's weight in the target (HACO: 0, no reward)").range(0, 1));
      v("proxy_weight", proxy_weight,
        Spec("HACO's proxy value term -c_p mean I (Q(s,a_p) - Q(s,a_w)); 0: none").min(0));
      v("alignment_weight", alignment_weight,
        Spec("PVP*'s (Q(s,a_p) - b)^2 + (Q(s,a_w) + b)^2 on takeover onsets; 0: none").min(0));
      v("alignment_bound", alignment_bound, Spec("PVP*'s value bound b").above(0));
      v("alignment_mean", alignment_mean,
        Spec("the alignment averaged over the onset rows (each weighs 1/onsets) or over the "
             "batch (PVP's code: 1/batch)")
            .one_of({"onsets", "batch"}));
      v("backup", backup,
        Spec("the next action of the target: the policy's sample, or the target actor's mean "
             "with backup_sigma noise (SiLRI; no entropy term)")
            .one_of({"policy", "target_actor"}));
      v("backup_sigma", backup_sigma, Spec("the target actor's noise (SiLRI: 0.05)").min(0));
    }
  };
  explicit BaseRlUpdate(Params params) : params_(std::move(params)) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
};

}  // namespace ohprl

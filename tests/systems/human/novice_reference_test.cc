// The novice corrector alone: a checkpoint's published actor, as the operator's reference, gives
// exactly that actor's mean action on each entity's observation (scaled as the arbiter scales),
// marked novice; the operator then gives novice segments; a missing checkpoint or an actor of
// another architecture is refused by name.
#include "systems/human/novice_reference.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "components/learner.h"
#include "components/safety.h"
#include "engine/nn/safetensors.h"
#include "engine/testing/system_harness.h"
#include "systems/human/simulated_operator.h"

namespace ohprl::testing {
namespace {

namespace fs = std::filesystem;

LearnerConfig tiny() {
  LearnerConfig c;
  c.observation_size = 2;
  c.action_size = 3;
  c.hidden = {8, 8};
  return c;
}

// a checkpoint holding `actor`, randomly initialised, as its published actor
std::string write_novice(const std::string& name, ActingPolicy& actor) {
  RandomStream init(21);
  actor.policy.initialize(actor.params, init);
  const std::string path = (fs::temp_directory_path() / name).string();
  const nn::Buffer<float>& v = actor.params.values();
  nn::write_safetensors(path,
                        {nn::tensor("snapshot.actor", std::vector<float>(v.begin(), v.end()))}, {});
  return path;
}

std::unique_ptr<SystemHarness> novice_harness(const std::string& checkpoint,
                                              const LearnerConfig& pipeline_config) {
  NoviceReference::Params p;
  p.checkpoint = checkpoint;
  return std::make_unique<SystemHarness>(
      std::make_shared<const NoviceReference>(p), 2, 0, "novice", [pipeline_config](World& w) {
        PolicySnapshot& s = w.emplace_resource<PolicySnapshot>();
        s.config = pipeline_config;
        w.emplace_resource<ActionScale>(
            ActionScale{0.05, 0.3, {true, true, true, false, false, false, false}});
      });
}

TEST(NoviceReference, GivesTheCheckpointActorsMeanActionMarkedNovice) {
  ActingPolicy actor(tiny());
  const std::string path = write_novice("ohprl-novice.safetensors", actor);
  auto h = novice_harness(path, tiny());
  h->component<Observation>(0).values = {0.3, -0.2};
  h->component<Observation>(1).values = {-0.5, 0.9};
  h->run();
  for (Entity e = 0; e < 2; ++e) {
    nn::Matrix<float> obs(2, 1), action;
    obs << static_cast<float>(h->component<Observation>(e).values[0]),
        static_cast<float>(h->component<Observation>(e).values[1]);
    actor.policy.mean_action(actor.params, obs, action, actor.tape);
    const ReferenceAction& r = h->component<ReferenceAction>(e);
    EXPECT_TRUE(r.novice);
    EXPECT_FALSE(r.has_wrong);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(r.action.delta_position[static_cast<std::size_t>(k)], 0.05 * action(k, 0), 1e-6)
          << e << " " << k;
    }
  }
  EXPECT_NE(h->component<ReferenceAction>(0).action.delta_position,
            h->component<ReferenceAction>(1).action.delta_position);
  fs::remove(path);
}

TEST(NoviceReference, AMissingCheckpointOrAnotherArchitectureIsRefusedByName) {
  EXPECT_THROW(
      {
        try {
          auto h = novice_harness("/nonexistent/novice.safetensors", tiny());
        } catch (const std::exception& e) {
          EXPECT_NE(std::string(e.what()).find("/nonexistent/novice.safetensors"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      std::exception);
  LearnerConfig wider = tiny();
  wider.hidden = {16, 16};
  ActingPolicy actor(wider);
  const std::string path = write_novice("ohprl-novice-wide.safetensors", actor);
  try {
    auto h = novice_harness(path, tiny());
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("not of this pipeline's learner architecture"),
              std::string::npos)
        << e.what();
  }
  fs::remove(path);
}

// the operator marks every segment it gives from a novice's guidance as novice
TEST(NoviceReference, TheOperatorsSegmentsFromANoviceAreNovice) {
  SimulatedOperator::Params p;
  p.stall_steps = 0;
  p.reaction_delay = 0;
  SystemHarness h(std::make_shared<const SimulatedOperator>(p), 1, 0, "operator");
  h.component<ReferenceAction>(0).novice = true;
  h.component<ReferenceAction>(0).action.delta_position = {0.01, 0.0, 0.0};
  h.component<SafetyStatus>(0).unsafe = true;
  h.component<EpisodeClock>(0).step = 1;
  h.run();
  EXPECT_TRUE(h.component<OperatorAction>(0).takeover);
  EXPECT_EQ(h.component<OperatorAction>(0).kind, TakeoverKind::novice);
}

}  // namespace
}  // namespace ohprl::testing

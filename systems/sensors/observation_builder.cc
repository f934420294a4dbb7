#include "systems/sensors/observation_builder.h"

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "components/arm.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/system_context.h"
#include "engine/pipeline/params.h"

namespace ohprl {

struct ObservationBuilder::Feature {
  std::string name;
  std::size_t size;
  std::function<void(Declaration&)> declare;
  std::function<void(const SystemContext&, Entity, double*)> extract;
};

namespace {

template <class Component, std::size_t N, class Get>
ObservationBuilder::Feature feature(std::string name, Get get) {
  return {std::move(name), N, [](Declaration& d) { d.read<Component>(); },
          [get](const SystemContext& c, Entity e, double* out) {
            const auto& value = get(c.read<Component>()[e]);
            std::copy(value.begin(), value.begin() + N, out);
          }};
}

// `get(component) - tcp position`: where something is as seen from the gripper (world axes), the
// quantity a reaching policy acts on; as a difference of two absolute positions a network must
// resolve centimetres out of inputs that vary by decimetres
template <class Component, class Get>
ObservationBuilder::Feature from_tcp(std::string name, Get get) {
  return {std::move(name), 3, [](Declaration& d) { d.read<Component>().template read<TcpState>(); },
          [get](const SystemContext& c, Entity e, double* out) {
            const auto& value = get(c.read<Component>()[e]);
            const auto& tcp = c.read<TcpState>()[e].position;
            for (std::size_t k = 0; k < 3; ++k) out[k] = value[k] - tcp[k];
          }};
}

std::vector<ObservationBuilder::Feature> make_features() {
  using F = ObservationBuilder::Feature;
  std::vector<F> all = {
      feature<TcpState, 3>("tcp_position", [](const TcpState& s) { return s.position; }),
      feature<TcpState, 4>("tcp_orientation", [](const TcpState& s) { return s.orientation; }),
      feature<TcpState, 3>("tcp_linear_velocity", [](const TcpState& s) { return s.linear_velocity; }),
      feature<TcpState, 3>("tcp_angular_velocity",
                           [](const TcpState& s) { return s.angular_velocity; }),
      feature<JointState, 7>("joint_position", [](const JointState& s) { return s.position; }),
      feature<JointState, 7>("joint_velocity", [](const JointState& s) { return s.velocity; }),
      feature<GripperState, 1>("gripper_width",
                               [](const GripperState& s) { return std::array<double, 1>{s.width}; }),
      feature<FlangeWrench, 3>("flange_force", [](const FlangeWrench& s) { return s.force; }),
      feature<FlangeWrench, 3>("flange_torque", [](const FlangeWrench& s) { return s.torque; }),
      feature<TaskLayout, 3>("goal_position", [](const TaskLayout& s) { return s.goal; }),
      from_tcp<TaskLayout>("goal_from_tcp", [](const TaskLayout& s) { return s.goal; }),
  };
  for (std::size_t i = 0; i < ObjectStates::kMaxBodies; ++i) {
    const std::string prefix = "object" + std::to_string(i) + "_";
    all.push_back(feature<ObjectStates, 3>(
        prefix + "position", [i](const ObjectStates& s) { return s.bodies[i].position; }));
    all.push_back(from_tcp<ObjectStates>(
        prefix + "from_tcp", [i](const ObjectStates& s) { return s.bodies[i].position; }));
    all.push_back(feature<ObjectStates, 4>(
        prefix + "orientation", [i](const ObjectStates& s) { return s.bodies[i].orientation; }));
    all.push_back(feature<ObjectStates, 3>("object" + std::to_string(i) + "_linear_velocity",
                                           [i](const ObjectStates& s) {
                                             return s.bodies[i].linear_velocity;
                                           }));
  }
  return all;
}

const std::vector<ObservationBuilder::Feature>& features() {
  static const std::vector<ObservationBuilder::Feature> all = make_features();
  return all;
}

}  // namespace

ObservationBuilder::ObservationBuilder(Params params) : params_(std::move(params)) {
  if (params_.features.empty()) throw std::invalid_argument("features lists at least one name");
  for (const std::string& name : params_.features) {
    auto it = std::find_if(features().begin(), features().end(),
                           [&](const Feature& f) { return f.name == name; });
    if (it == features().end()) {
      throw std::invalid_argument(unknown_name_message("feature", name, feature_names()));
    }
    if (std::find(features_.begin(), features_.end(), &*it) != features_.end()) {
      throw std::invalid_argument("feature '" + name + "' is listed twice");
    }
    features_.push_back(&*it);
  }
  if (!params_.scales.empty() && params_.scales.size() != params_.features.size()) {
    throw std::invalid_argument("scales has " + std::to_string(params_.scales.size()) +
                                " numbers for " + std::to_string(params_.features.size()) +
                                " features: give one per feature, or none");
  }
}

ObservationBuilder::~ObservationBuilder() = default;

std::vector<std::string> ObservationBuilder::feature_names() {
  std::vector<std::string> names;
  for (const Feature& f : features()) names.push_back(f.name);
  return names;
}

void ObservationBuilder::declare(Declaration& d) const {
  d.in_phase(Phase::sense).write<Observation>().create<ObservationLayout>();
  for (const Feature* f : features_) f->declare(d);
}

void ObservationBuilder::prepare(SystemContext& context) const {
  ObservationLayout& layout = context.emplace<ObservationLayout>();
  for (std::size_t i = 0; i < features_.size(); ++i) {
    const Feature* f = features_[i];
    const double scale = params_.scales.empty() ? 1.0 : params_.scales[i];
    layout.features.push_back({f->name, layout.size, f->size, scale});
    layout.size += f->size;
  }
  for (Observation& o : context.write<Observation>()) o.values.assign(layout.size, 0.0);
}

void ObservationBuilder::run(SystemContext& context) const {
  const auto observations = context.write<Observation>();
  context.for_each_entity([&](Entity e) {
    double* out = observations[e].values.data();
    for (std::size_t i = 0; i < features_.size(); ++i) {
      const Feature* f = features_[i];
      f->extract(context, e, out);
      if (!params_.scales.empty() && params_.scales[i] != 1.0) {
        for (std::size_t k = 0; k < f->size; ++k) out[k] *= params_.scales[i];
      }
      out += f->size;
    }
  });
}

}  // namespace ohprl

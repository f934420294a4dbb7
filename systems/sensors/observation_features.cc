#include "systems/sensors/observation_features.h"

#include <algorithm>
#include <stdexcept>

#include "engine/pipeline/params.h"

namespace ohprl {
namespace {

template <std::size_t N, class Array>
void put(const Array& values, double* out) {
  std::copy(values.begin(), values.begin() + N, out);
}

// where something is as seen from the gripper (world axes), the quantity a reaching policy acts
// on; as a difference of two absolute positions a network must resolve centimetres out of inputs
// that vary by decimetres
void from_tcp(const std::array<double, 3>& position, const TcpState& tcp, double* out) {
  for (std::size_t k = 0; k < 3; ++k) out[k] = position[k] - tcp.position[k];
}

// `position` in the frame of a body at `origin` turned by `q` (w x y z): q^-1 (position - origin)
void in_frame(const std::array<double, 3>& position, const BodyState& frame, double* out) {
  const auto& q = frame.orientation;
  const double v[3] = {position[0] - frame.position[0], position[1] - frame.position[1],
                       position[2] - frame.position[2]};
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  // rows of R^T, R the rotation matrix of q
  out[0] =
      (1 - 2 * (y * y + z * z)) * v[0] + 2 * (x * y + w * z) * v[1] + 2 * (x * z - w * y) * v[2];
  out[1] =
      2 * (x * y - w * z) * v[0] + (1 - 2 * (x * x + z * z)) * v[1] + 2 * (y * z + w * x) * v[2];
  out[2] =
      2 * (x * z + w * y) * v[0] + 2 * (y * z - w * x) * v[1] + (1 - 2 * (x * x + y * y)) * v[2];
}

const BodyState& body(const SensorReadings& r, int i) {
  return r.objects->bodies[static_cast<std::size_t>(i)];
}

std::vector<ObservationFeature> make_features() {
  using R = const SensorReadings&;
  std::vector<ObservationFeature> all = {
      {"tcp_position", 3, kNeedsTcp, [](R r, int, double* o) { put<3>(r.tcp->position, o); }},
      {"tcp_orientation", 4, kNeedsTcp, [](R r, int, double* o) { put<4>(r.tcp->orientation, o); }},
      {"tcp_linear_velocity", 3, kNeedsTcp,
       [](R r, int, double* o) { put<3>(r.tcp->linear_velocity, o); }},
      {"tcp_angular_velocity", 3, kNeedsTcp,
       [](R r, int, double* o) { put<3>(r.tcp->angular_velocity, o); }},
      {"joint_position", 7, kNeedsJoints,
       [](R r, int, double* o) { put<7>(r.joints->position, o); }},
      {"joint_velocity", 7, kNeedsJoints,
       [](R r, int, double* o) { put<7>(r.joints->velocity, o); }},
      {"gripper_width", 1, kNeedsGripper, [](R r, int, double* o) { o[0] = r.gripper->width; }},
      {"flange_force", 3, kNeedsWrench, [](R r, int, double* o) { put<3>(r.wrench->force, o); }},
      {"flange_torque", 3, kNeedsWrench, [](R r, int, double* o) { put<3>(r.wrench->torque, o); }},
      {"goal_position", 3, kNeedsLayout, [](R r, int, double* o) { put<3>(r.layout->goal, o); }},
      {"goal_from_tcp", 3, kNeedsLayout | kNeedsTcp,
       [](R r, int, double* o) { from_tcp(r.layout->goal, *r.tcp, o); }},
      {"image_features", 0, kNeedsImages,
       [](R r, int, double* o) { std::copy(r.images->values.begin(), r.images->values.end(), o); }},
  };
  for (int i = 0; i < ObjectStates::kMaxBodies; ++i) {
    const std::string prefix = "object" + std::to_string(i) + "_";
    all.push_back({prefix + "position", 3, kNeedsObjects,
                   [](R r, int k, double* o) { put<3>(body(r, k).position, o); }, i});
    all.push_back({prefix + "from_tcp", 3, kNeedsObjects | kNeedsTcp,
                   [](R r, int k, double* o) { from_tcp(body(r, k).position, *r.tcp, o); }, i});
    all.push_back({prefix + "orientation", 4, kNeedsObjects,
                   [](R r, int k, double* o) { put<4>(body(r, k).orientation, o); }, i});
    all.push_back({prefix + "linear_velocity", 3, kNeedsObjects,
                   [](R r, int k, double* o) { put<3>(body(r, k).linear_velocity, o); }, i});
    if (i == 0) continue;
    // a part as seen from the object it belongs to (the bell's button in the bell's frame): what
    // a camera tells of a mechanism, whatever the object's pose
    all.push_back(
        {prefix + "in_object0", 3, kNeedsObjects,
         [](R r, int k, double* o) { in_frame(body(r, k).position, r.objects->bodies[0], o); }, i});
  }
  return all;
}

}  // namespace

const std::vector<ObservationFeature>& observation_features() {
  static const std::vector<ObservationFeature> all = make_features();
  return all;
}

std::vector<std::string> observation_feature_names() {
  std::vector<std::string> names;
  for (const ObservationFeature& f : observation_features()) names.push_back(f.name);
  return names;
}

std::vector<const ObservationFeature*> find_observation_features(
    const std::vector<std::string>& names) {
  if (names.empty()) throw std::invalid_argument("features lists at least one name");
  std::vector<const ObservationFeature*> found;
  for (const std::string& name : names) {
    const auto& all = observation_features();
    auto it = std::find_if(all.begin(), all.end(),
                           [&](const ObservationFeature& f) { return f.name == name; });
    if (it == all.end()) {
      throw std::invalid_argument(
          unknown_name_message("feature", name, observation_feature_names()));
    }
    if (std::find(found.begin(), found.end(), &*it) != found.end()) {
      throw std::invalid_argument("feature '" + name + "' is listed twice");
    }
    found.push_back(&*it);
  }
  return found;
}

unsigned sensor_needs(const std::vector<const ObservationFeature*>& features) {
  unsigned needs = 0;
  for (const ObservationFeature* f : features) needs |= f->needs;
  return needs;
}

}  // namespace ohprl

namespace ohprl {
namespace {

template <class T>
const T* reading(const SystemContext& c, unsigned needs, unsigned bit, Entity e) {
  return (needs & bit) != 0 ? &c.read<T>()[e] : nullptr;
}

}  // namespace

void declare_sensor_readings(Declaration& d, unsigned needs) {
  if (needs & kNeedsTcp) d.read<TcpState>();
  if (needs & kNeedsJoints) d.read<JointState>();
  if (needs & kNeedsGripper) d.read<GripperState>();
  if (needs & kNeedsWrench) d.read<FlangeWrench>();
  if (needs & kNeedsObjects) d.read<ObjectStates>();
  if (needs & kNeedsLayout) d.read<TaskLayout>();
  if (needs & kNeedsImages) d.read<ImageFeatures>();
}

SensorReadings sensor_readings(const SystemContext& c, unsigned needs, Entity e) {
  return {reading<TcpState>(c, needs, kNeedsTcp, e),
          reading<JointState>(c, needs, kNeedsJoints, e),
          reading<GripperState>(c, needs, kNeedsGripper, e),
          reading<FlangeWrench>(c, needs, kNeedsWrench, e),
          reading<ObjectStates>(c, needs, kNeedsObjects, e),
          reading<TaskLayout>(c, needs, kNeedsLayout, e),
          reading<ImageFeatures>(c, needs, kNeedsImages, e)};
}

}  // namespace ohprl

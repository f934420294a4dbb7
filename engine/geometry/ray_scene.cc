#include "engine/geometry/ray_scene.h"

#include <embree3/rtcore.h>

#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

namespace ohprl::geometry {
namespace {

// One device per process: Embree's devices are heavy (thread pools, caches) and thread-safe.
std::shared_ptr<RTCDeviceTy> shared_device() {
  static std::mutex mutex;
  static std::weak_ptr<RTCDeviceTy> existing;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto device = existing.lock()) return device;
  RTCDevice raw = rtcNewDevice(nullptr);
  if (raw == nullptr) throw std::runtime_error("Embree: could not create a device");
  rtcSetDeviceErrorFunction(
      raw,
      [](void*, RTCError code, const char* message) {
        std::fprintf(stderr, "Embree error %d: %s\n", static_cast<int>(code), message);
      },
      nullptr);
  std::shared_ptr<RTCDeviceTy> device(raw, [](RTCDevice d) { rtcReleaseDevice(d); });
  existing = device;
  return device;
}

}  // namespace

RayScene::RayScene() : device_(shared_device()) {
  top_ = rtcNewScene(device_.get());
  // poses change every tick: a fast-to-refit top level
  rtcSetSceneFlags(top_, RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(top_, RTC_BUILD_QUALITY_LOW);
}

RayScene::~RayScene() {
  for (Body& b : bodies_) rtcReleaseScene(b.scene);
  if (top_ != nullptr) rtcReleaseScene(top_);
}

RayScene::RayScene(RayScene&& other) noexcept
    : device_(std::move(other.device_)), top_(other.top_), bodies_(std::move(other.bodies_)) {
  other.top_ = nullptr;
  other.bodies_.clear();
}

RayScene& RayScene::operator=(RayScene&& other) noexcept {
  // what this held is released by `other`'s destructor
  std::swap(device_, other.device_);
  std::swap(top_, other.top_);
  std::swap(bodies_, other.bodies_);
  return *this;
}

int RayScene::add_body(const TriangleMesh& mesh, unsigned mask, std::vector<int> parts) {
  if (!parts.empty() && parts.size() != mesh.triangles.size()) {
    throw std::invalid_argument("RayScene::add_body: one part id per triangle, or none");
  }
  Body body;
  body.parts = std::move(parts);
  body.scene = rtcNewScene(device_.get());
  rtcSetSceneFlags(body.scene, RTC_SCENE_FLAG_ROBUST);
  if (!mesh.empty()) {
    RTCGeometry g = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices.size()));
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      v[3 * i] = mesh.vertices[i].x();
      v[3 * i + 1] = mesh.vertices[i].y();
      v[3 * i + 2] = mesh.vertices[i].z();
    }
    auto* ix = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                mesh.triangles.size()));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k)
        ix[3 * t + static_cast<std::size_t>(k)] = mesh.triangles[t][static_cast<std::size_t>(k)];
    }
    rtcCommitGeometry(g);
    rtcAttachGeometry(body.scene, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(body.scene);

  body.instance = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(body.instance, body.scene);
  rtcSetGeometryMask(body.instance, mask);
  const Eigen::Matrix<float, 3, 4> identity = Eigen::Matrix<float, 3, 4>::Identity();
  rtcSetGeometryTransform(body.instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity.data());
  rtcCommitGeometry(body.instance);
  const unsigned id = rtcAttachGeometry(top_, body.instance);
  rtcReleaseGeometry(body.instance);  // the top scene holds it
  if (id != bodies_.size()) throw std::logic_error("RayScene: unexpected Embree geometry id");
  bodies_.push_back(std::move(body));
  return static_cast<int>(id);
}

void RayScene::set_pose(int body, const Eigen::Isometry3f& pose) {
  const Eigen::Matrix<float, 3, 4> m = pose.matrix().topRows<3>();  // column-major 3x4
  Body& b = bodies_.at(static_cast<std::size_t>(body));
  b.rotation = pose.linear();
  RTCGeometry g = b.instance;
  rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m.data());
  rtcCommitGeometry(g);
}

void RayScene::commit() {
  rtcCommitScene(top_);
}

RayHit RayScene::cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                      float max_distance, unsigned mask) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = origin.x();
  rh.ray.org_y = origin.y();
  rh.ray.org_z = origin.z();
  rh.ray.dir_x = direction.x();
  rh.ray.dir_y = direction.y();
  rh.ray.dir_z = direction.z();
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = max_distance;
  rh.ray.mask = mask;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(top_, &context, &rh);
  RayHit hit;
  if (rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID) {
    hit.distance = rh.ray.tfar;
    fill(hit, rh.hit.instID[0], rh.hit.primID, {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z});
  }
  return hit;
}

void RayScene::cast16(const RayPacket16& packet, unsigned mask,
                      std::array<RayHit, 16>& hits) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[16];
  for (int i = 0; i < 16; ++i) {
    valid[i] = packet.active[static_cast<std::size_t>(i)] ? -1 : 0;
    const auto k = static_cast<std::size_t>(i);
    rh.ray.org_x[i] = packet.ox[k];
    rh.ray.org_y[i] = packet.oy[k];
    rh.ray.org_z[i] = packet.oz[k];
    rh.ray.dir_x[i] = packet.dx[k];
    rh.ray.dir_y[i] = packet.dy[k];
    rh.ray.dir_z[i] = packet.dz[k];
    rh.ray.tnear[i] = 0.0f;
    rh.ray.tfar[i] = packet.max_distance[k];
    rh.ray.mask[i] = mask;
    rh.ray.time[i] = 0.0f;
    rh.ray.flags[i] = 0;
    rh.ray.id[i] = static_cast<unsigned>(i);
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, top_, &context, &rh);
  for (int i = 0; i < 16; ++i) {
    RayHit& hit = hits[static_cast<std::size_t>(i)];
    hit = RayHit{};
    if (valid[i] == 0 || rh.hit.instID[0][i] == RTC_INVALID_GEOMETRY_ID) continue;
    hit.distance = rh.ray.tfar[i];
    fill(hit, rh.hit.instID[0][i], rh.hit.primID[i],
         {rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]});
  }
}

void RayScene::fill(RayHit& hit, unsigned body, unsigned primitive,
                    const Eigen::Vector3f& local_normal) const {
  const Body& b = bodies_[body];
  hit.body = static_cast<int>(body);
  if (!b.parts.empty()) hit.part = b.parts[primitive];
  hit.normal = (b.rotation * local_normal).normalized();
}

}  // namespace ohprl::geometry

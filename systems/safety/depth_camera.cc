#include "systems/safety/depth_camera.h"

#include <cmath>
#include <stdexcept>

#include "components/episode.h"
#include "components/safety.h"
#include "components/sim.h"
#include "engine/core/system_context.h"

namespace ohprl {
namespace {

// Casts the camera's image, 16 pixels per packet, and keeps the hits as world points.
void scan(const mjModel* m, const mjData* d, int camera, const DepthCamera::CameraParams& p,
          double max_range, const geometry::RayScene& scene, DepthScan& out) {
  Eigen::Matrix3f rotation;  // columns: the camera's axes in the world; it looks along -z
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      rotation(i, j) = static_cast<float>(d->cam_xmat[9 * camera + 3 * i + j]);
  }
  out.origin = Eigen::Vector3f(static_cast<float>(d->cam_xpos[3 * camera]),
                               static_cast<float>(d->cam_xpos[3 * camera + 1]),
                               static_cast<float>(d->cam_xpos[3 * camera + 2]));
  const float tan_half =
      std::tan(0.5f * static_cast<float>(m->cam_fovy[camera]) * 3.14159265f / 180.0f);
  const float aspect = static_cast<float>(p.width) / static_cast<float>(p.height);
  const int pixels = p.width * p.height;
  out.points.clear();
  geometry::RayPacket16 packet;
  std::array<geometry::RayHit, 16> hits;
  std::array<Eigen::Vector3f, 16> directions;
  for (int first = 0; first < pixels; first += 16) {
    for (int k = 0; k < 16; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const int pixel = first + k;
      packet.active[i] = pixel < pixels;
      if (!packet.active[i]) continue;
      const int u = pixel % p.width, v = pixel / p.width;
      const float x = (2.0f * (static_cast<float>(u) + 0.5f) / static_cast<float>(p.width) - 1.0f) *
                      tan_half * aspect;
      const float y =
          (1.0f - 2.0f * (static_cast<float>(v) + 0.5f) / static_cast<float>(p.height)) * tan_half;
      directions[i] = (rotation * Eigen::Vector3f(x, y, -1.0f)).normalized();
      packet.ox[i] = out.origin.x();
      packet.oy[i] = out.origin.y();
      packet.oz[i] = out.origin.z();
      packet.dx[i] = directions[i].x();
      packet.dy[i] = directions[i].y();
      packet.dz[i] = directions[i].z();
      packet.max_distance[i] = static_cast<float>(max_range);
    }
    scene.cast16(packet, ray_mask::kMapped, hits);
    for (std::size_t i = 0; i < 16; ++i) {
      if (packet.active[i] && hits[i].hit())
        out.points.push_back(out.origin + hits[i].distance * directions[i]);
    }
  }
}

}  // namespace

DepthCamera::DepthCamera(Params params) : params_(std::move(params)) {
  if (params_.cameras.empty()) throw std::invalid_argument("cameras lists at least one camera");
}

void DepthCamera::prepare(SystemContext& context) const {
  const mjModel* m = context.read<MujocoScene>().model.get();
  for (const CameraParams& c : params_.cameras) {
    if (mj_name2id(m, mjOBJ_CAMERA, c.name.c_str()) < 0) {
      throw std::invalid_argument("cameras: the scene has no camera named '" + c.name + "'");
    }
  }
  const auto scans = context.write<DepthScans>();
  for (Entity e = 0; e < context.entities(); ++e) {
    scans[e].cameras.assign(params_.cameras.size(), DepthScan{});
    for (std::size_t c = 0; c < params_.cameras.size(); ++c) {
      scans[e].cameras[c].camera = params_.cameras[c].name;
      scans[e].cameras[c].points.reserve(
          static_cast<std::size_t>(params_.cameras[c].width * params_.cameras[c].height));
    }
  }
}

void DepthCamera::run(SystemContext& context, const View& data) const {
  const mjModel* m = data.get<MujocoScene>().model.get();
  const RayScenes& scenes = data.get<RayScenes>();
  const auto states = data.get<SimState>();
  const auto clocks = data.get<EpisodeClock>();
  const auto scans = data.get<DepthScans>();
  const std::uint64_t tick = context.tick();
  context.for_each_entity([&](Entity e) {
    if (clocks[e].step != 0 && tick % static_cast<std::uint64_t>(params_.period) != 0) return;
    for (std::size_t c = 0; c < params_.cameras.size(); ++c) {
      const CameraParams& p = params_.cameras[c];
      const int camera = mj_name2id(m, mjOBJ_CAMERA, p.name.c_str());
      DepthScan& out = scans[e].cameras[c];
      scan(m, states[e].data.get(), camera, p, params_.max_range, scenes.entities[e].scene, out);
      out.tick = tick;
    }
  });
}

}  // namespace ohprl

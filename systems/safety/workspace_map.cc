#include "systems/safety/workspace_map.h"

#include <stdexcept>

#include "components/episode.h"
#include "components/safety.h"
#include "components/sim.h"
#include "engine/core/system_context.h"

namespace ohprl {
namespace {

Eigen::Vector3d vec3(const std::vector<double>& v) {
  return {v[0], v[1], v[2]};
}

geometry::Bounds bounds_of(const WorkspaceMapUpdate::Params& p) {
  return {vec3(p.bounds_low), vec3(p.bounds_high)};
}

int body_id(const mjModel* m, const std::string& name) {
  return name.empty() ? 0 : mj_name2id(m, mjOBJ_BODY, name.c_str());
}

// the volume placed at its body's current position
geometry::Volume place(const WorkspaceMapUpdate::VolumeParams& p, const mjModel* m,
                       const mjData* d) {
  const int body = body_id(m, p.body);
  const Eigen::Vector3d origin(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
  geometry::Volume v;
  v.center = origin + vec3(p.offset);
  if (p.shape == "box") {
    v.shape = geometry::Volume::Shape::box;
    v.half_extents = vec3(p.half_extents);
  } else {
    v.shape = geometry::Volume::Shape::cylinder;
    v.radius = p.radius;
    v.inner_radius = p.inner_radius;
    v.z_low = v.center.z() + p.z_low;
    v.z_high = v.center.z() + p.z_high;
  }
  return v;
}

void check_volume(const WorkspaceMapUpdate::VolumeParams& v, const char* list) {
  const std::string where = std::string(list) + " '" + v.name + "': ";
  if (v.shape == "box" &&
      (v.half_extents[0] <= 0 || v.half_extents[1] <= 0 || v.half_extents[2] <= 0)) {
    throw std::invalid_argument(where + "a box needs positive half_extents");
  }
  if (v.shape == "cylinder") {
    if (v.radius <= 0) throw std::invalid_argument(where + "a cylinder needs a positive radius");
    if (v.inner_radius >= v.radius)
      throw std::invalid_argument(where + "inner_radius must be below radius");
    if (v.z_high <= v.z_low) throw std::invalid_argument(where + "z_high must be above z_low");
  }
}

}  // namespace

WorkspaceMapUpdate::WorkspaceMapUpdate(Params params) : params_(std::move(params)) {
  for (int k = 0; k < 3; ++k) {
    if (params_.bounds_high[static_cast<std::size_t>(k)] <=
        params_.bounds_low[static_cast<std::size_t>(k)]) {
      throw std::invalid_argument("bounds_high must be above bounds_low on every axis");
    }
  }
  if (params_.keep_out.size() > 250) throw std::invalid_argument("keep_out: at most 250 volumes");
  for (const VolumeParams& v : params_.keep_out) check_volume(v, "keep_out");
  for (const VolumeParams& v : params_.allowed) check_volume(v, "allowed");
}

void WorkspaceMapUpdate::prepare(SystemContext& context) const {
  const mjModel* m = context.read<MujocoScene>().model.get();
  for (const auto* list : {&params_.keep_out, &params_.allowed}) {
    for (const VolumeParams& v : *list) {
      if (body_id(m, v.body) < 0) {
        throw std::invalid_argument("volume '" + v.name + "': the scene has no body named '" +
                                    v.body + "'");
      }
    }
  }
  WorkspaceMaps& maps = context.emplace<WorkspaceMaps>();
  for (Entity e = 0; e < context.entities(); ++e) {
    WorkspaceMap map{geometry::OccupancyMap(params_.resolution, bounds_of(params_),
                                            params_.max_range, params_.carve_depth),
                     geometry::UnsafeGrid(bounds_of(params_), params_.resolution),
                     {},
                     0,
                     0};
    for (const VolumeParams& v : params_.keep_out) map.keep_out_names.push_back(v.name);
    maps.entities.push_back(std::move(map));
  }
}

void WorkspaceMapUpdate::run(SystemContext& context, const View& data) const {
  const mjModel* m = data.get<MujocoScene>().model.get();
  const auto scans = data.get<DepthScans>();
  const auto clocks = data.get<EpisodeClock>();
  const auto states = data.get<SimState>();
  WorkspaceMaps& maps = data.get<WorkspaceMaps>();
  const std::uint64_t tick = context.tick();
  context.for_each_entity([&](Entity e) {
    WorkspaceMap& map = maps.entities[e];
    const bool reset = clocks[e].step == 0;
    const bool update =
        params_.update_period > 0 && tick % static_cast<std::uint64_t>(params_.update_period) == 0;
    if (!reset && !update) return;
    if (reset) map.occupancy.clear();
    for (const DepthScan& scan : scans[e].cameras) {
      if (scan.tick == tick) map.occupancy.insert_scan(scan.origin, scan.points);
    }
    map.unsafe.clear();
    map.occupancy.for_each_occupied([&](const Eigen::Vector3d& centre, double size) {
      map.unsafe.mark_inflated(centre, size, params_.inflation);
    });
    const mjData* d = states[e].data.get();
    for (std::size_t k = 0; k < params_.keep_out.size(); ++k) {
      map.unsafe.mark(place(params_.keep_out[k], m, d),
                      static_cast<std::uint8_t>(geometry::UnsafeGrid::kFirstKeepOut + k));
    }
    for (const VolumeParams& v : params_.allowed)
      map.unsafe.mark(place(v, m, d), geometry::UnsafeGrid::kSafe);
    map.built_tick = tick;
    ++map.updates;
  });
}

}  // namespace ohprl

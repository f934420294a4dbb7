#include "systems/sim/mujoco_scene.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

namespace ohprl {
namespace {

namespace fs = std::filesystem;

extern "C" void throw_mujoco_error(const char* message) {
  throw MujocoError(std::string("MuJoCo: ") + message);
}

extern "C" void print_mujoco_warning(const char* message) {
  std::fprintf(stderr, "MuJoCo warning: %s\n", message);
}

int find(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw std::invalid_argument("the scene has no " + std::string(what) + " named '" + name +
                                "' (the arm of assets/robots/panda.xml provides it)");
  }
  return id;
}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_mujoco_error;
    mju_user_warning = print_mujoco_warning;
  });
}

std::string assets_directory() {
  if (const char* env = std::getenv("OHPRL_ASSETS"); env != nullptr && *env != '\0') return env;
  return OHPRL_ASSETS_DIR;
}

std::string resolve_asset(const std::string& path) {
  install_mujoco_handlers();
  const fs::path given(path);
  const fs::path full = given.is_absolute() ? given : fs::path(assets_directory()) / given;
  std::error_code error;
  if (!fs::is_regular_file(full, error)) {
    throw std::invalid_argument("no scene file '" + full.string() + "'" +
                                (given.is_absolute() ? std::string()
                                                     : " (relative paths are under the assets "
                                                       "directory; set OHPRL_ASSETS to move it)"));
  }
  return full.string();
}

std::shared_ptr<mjModel> load_scene(const std::string& resolved_path) {
  install_mujoco_handlers();
  char error[1000] = "";
  mjModel* model = mj_loadXML(resolved_path.c_str(), nullptr, error, sizeof error);
  if (model == nullptr) {
    throw std::invalid_argument("cannot load scene '" + resolved_path + "': " + error);
  }
  if (error[0] != '\0') print_mujoco_warning(error);
  return std::shared_ptr<mjModel>(model, [](mjModel* m) { mj_deleteModel(m); });
}

std::shared_ptr<mjModel> load_scene_text(const std::string& xml, const std::string& directory) {
  // MuJoCo 2.2.2 loads from files (or a VFS); a temporary file beside the includes is simplest
  static std::atomic<int> serial{0};
  const fs::path path = fs::path(directory) / (".ohprl-scene-" + std::to_string(::getpid()) + "-" +
                                               std::to_string(serial++) + ".xml");
  std::ofstream out(path);
  out << xml;
  out.close();
  if (!out) throw RuntimeError("cannot write the temporary scene '" + path.string() + "'");
  try {
    auto model = load_scene(path.string());
    fs::remove(path);
    return model;
  } catch (...) {
    fs::remove(path);
    throw;
  }
}

RobotIndex index_robot(const mjModel* m) {
  install_mujoco_handlers();
  RobotIndex r;
  for (int i = 0; i < 7; ++i) {
    const std::string n = std::to_string(i + 1);
    const int joint = find(m, mjOBJ_JOINT, "joint" + n, "joint");
    r.qpos[i] = m->jnt_qposadr[joint];
    r.dof[i] = m->jnt_dofadr[joint];
    const int a = r.actuator[i] = find(m, mjOBJ_ACTUATOR, "actuator" + n, "actuator");
    // the law writes torques straight into ctrl: a unit-gear motor on its own joint
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != joint ||
        m->actuator_gear[6 * a] != 1.0 || m->actuator_gainprm[mjNGAIN * a] != 1.0 ||
        m->actuator_biastype[a] != mjBIAS_NONE) {
      throw std::invalid_argument("actuator" + n + " must be a <motor> with gear 1 on joint" + n);
    }
    const double low = m->actuator_ctrlrange[2 * a], high = m->actuator_ctrlrange[2 * a + 1];
    if (!m->actuator_ctrllimited[a] || !(high > 0.0) || low != -high) {
      throw std::invalid_argument("actuator" + n +
                                  " needs a symmetric ctrlrange (the joint's torque limit)");
    }
    r.torque_limit[i] = high;
  }
  for (int i = 0; i < 2; ++i) {
    const int joint = find(m, mjOBJ_JOINT, "finger_joint" + std::to_string(i + 1), "joint");
    r.finger_qpos[i] = m->jnt_qposadr[joint];
  }
  r.gripper_actuator = find(m, mjOBJ_ACTUATOR, "gripper", "actuator");
  r.tcp_site = find(m, mjOBJ_SITE, "tcp", "site");
  r.arm_root = find(m, mjOBJ_BODY, "link0", "body");
  r.flange_site = find(m, mjOBJ_SITE, "flange", "site");
  r.force_sensor = m->sensor_adr[find(m, mjOBJ_SENSOR, "flange_force", "sensor")];
  r.torque_sensor = m->sensor_adr[find(m, mjOBJ_SENSOR, "flange_torque", "sensor")];
  r.arm_index_of_dof.assign(static_cast<std::size_t>(m->nv), -1);
  for (int i = 0; i < 7; ++i) r.arm_index_of_dof[static_cast<std::size_t>(r.dof[i])] = i;
  return r;
}

double arm_contact_force(const mjModel* model, const mjData* data, int geom, int arm_root) {
  double total = 0.0;
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& c = data->contact[i];
    int other = -1;
    if (c.geom1 == geom) other = c.geom2;
    if (c.geom2 == geom) other = c.geom1;
    if (other < 0 || !is_arm_body(model, model->geom_bodyid[other], arm_root)) continue;
    mjtNum force[6];
    mj_contactForce(model, data, i, force);
    total += std::abs(force[0]);
  }
  return total;
}

void reset_to_home(const mjModel* model, const RobotIndex& robot, mjData* data) {
  mj_resetData(model, data);
  for (int i = 0; i < 7; ++i) data->qpos[robot.qpos[i]] = kHomePosture[i];
  for (int adr : robot.finger_qpos) data->qpos[adr] = 0.04;
  data->ctrl[robot.gripper_actuator] = 255.0;
  mj_forward(model, data);
}

MjDataPtr make_data_at_home(const mjModel* model, const RobotIndex& robot) {
  install_mujoco_handlers();
  MjDataPtr data(mj_makeData(model));
  if (!data) throw RuntimeError("MuJoCo could not allocate mjData (out of memory?)");
  reset_to_home(model, robot, data.get());
  return data;
}

MujocoScene::MujocoScene(std::shared_ptr<const mjModel> model_in, std::string path_in,
                         int substeps_in)
    : model(std::move(model_in)),
      path(std::move(path_in)),
      substeps(substeps_in),
      control_dt(substeps_in * model->opt.timestep),
      robot(index_robot(model.get())) {}

}  // namespace ohprl

#include "sessions/live_view.h"

#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <thread>
#include <utility>

#include "components/episode.h"
#include "components/operator.h"
#include "components/safety.h"
#include "components/sim.h"
#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "engine/geometry/unsafe_grid.h"
#include "engine/run/stop_signal.h"
#include "sessions/viewer_protocol.h"

extern char** environ;

namespace ohprl::sessions {
namespace {

constexpr std::size_t kRollingEpisodes = 20;
static_assert(viewer::Region::kFirstKeepOut == geometry::UnsafeGrid::kFirstKeepOut);

// the keys the window last sent, for a keyboard_operator
class WindowKeys final : public KeyboardSource {
 public:
  explicit WindowKeys(std::shared_ptr<std::bitset<kKeyCount>> keys) : keys_(std::move(keys)) {}
  KeyboardReading read() override { return {*keys_}; }

 private:
  std::shared_ptr<std::bitset<kKeyCount>> keys_;
};

// ohprl-viewer beside this program, or OHPRL_VIEWER
std::string viewer_program() {
  if (const char* env = std::getenv("OHPRL_VIEWER"); env != nullptr && *env != '\0') return env;
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n <= 0) throw RuntimeError("--view: cannot find this program's directory");
  std::string dir(self, static_cast<std::size_t>(n));
  dir = dir.substr(0, dir.rfind('/'));
  return dir + "/ohprl-viewer";
}

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.0f%%", 100.0 * fraction);
  return text;
}

}  // namespace

LiveView::LiveView(World& world, const std::string& title, std::string screenshot)
    : world_(world),
      screenshot_(std::move(screenshot)),
      keys_(std::make_shared<std::bitset<kKeyCount>>()) {
  check_view_request(true, screenshot_);
  if (!world.has<MujocoScene>()) {
    throw UsageError("--view shows a MuJoCo scene: the pipeline has no mujoco_physics");
  }
  if (world.entities() == 0) throw UsageError("--view shows entity 0: the run has none");
  const std::string program = viewer_program();
  if (::access(program.c_str(), X_OK) != 0) {
    throw RuntimeError("--view: no viewer program at '" + program +
                       "' (this build has no window: install libglfw3-dev and rebuild)");
  }
  // the model goes to the window as MuJoCo's binary file: a scene the tasks build is not a file
  char model_path[] = "/tmp/ohprl-view-XXXXXX.mjb";
  const int model_fd = ::mkstemps(model_path, 4);
  if (model_fd < 0) throw RuntimeError("--view: cannot create a temporary model file in /tmp");
  ::close(model_fd);
  mj_saveModel(world.resource<MujocoScene>().model.get(), model_path, nullptr, 0);
  // a little under the control period, so that a run paced at the control rate sends every step
  frame_interval_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(0.8 * world.resource<MujocoScene>().control_dt));

  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    ::unlink(model_path);
    throw RuntimeError("--view: cannot create a socket pair");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 3);  // dup2 clears close-on-exec
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);  // a signal mask the run holds is not its
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  std::string fd_text = "3";
  std::vector<char*> argv = {const_cast<char*>(program.c_str()), model_path, fd_text.data(),
                             const_cast<char*>(title.c_str()), nullptr};
  const int spawned =
      ::posix_spawn(&pid_, program.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(fds[1]);
  channel_ = std::make_unique<viewer::Channel>(fds[0]);
  if (spawned != 0) {
    pid_ = -1;
    ::unlink(model_path);
    throw RuntimeError("--view: cannot start '" + program + "'");
  }
  const auto answer = channel_->receive(60000);  // a software GL context takes a moment
  ::unlink(model_path);
  if (!answer || answer->type != viewer::MessageType::ready) {
    const std::string why = answer && answer->type == viewer::MessageType::error
                                ? viewer::payload_text(answer->payload)
                                : "it ended without saying why";
    end_viewer();  // no destructor runs for a constructor that throws
    throw RuntimeError("--view: the viewer window did not open: " + why);
  }
  if (world.has<KeyboardDevice>()) {
    world.resource<KeyboardDevice>().source = std::make_unique<WindowKeys>(keys_);
  }
  send_region();
}

LiveView::~LiveView() {
  end_viewer();
}

void LiveView::end_viewer() noexcept {
  channel_.reset();  // the hang-up ends the viewer
  if (pid_ <= 0) return;
  const pid_t pid = std::exchange(pid_, -1);
  for (int i = 0; i < 200; ++i) {  // 2 s to close its window
    if (::waitpid(pid, nullptr, WNOHANG) == pid) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

void LiveView::send_region() {
  if (!world_.has<WorkspaceMaps>()) return;
  const WorkspaceMaps& maps = world_.resource<WorkspaceMaps>();
  if (maps.entities.empty() || maps.entities[0].updates == region_updates_) return;
  const WorkspaceMap& map = maps.entities[0];
  viewer::Region region;
  region.cell = map.unsafe.resolution();
  map.unsafe.for_each_unsafe([&](const Eigen::Vector3d& c, std::uint8_t label) {
    region.centres.insert(
        region.centres.end(),
        {static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())});
    region.labels.push_back(label);
  });
  // a map update is worth waiting for; it is rare (each reset, or the map's period)
  channel_->send(viewer::MessageType::region, viewer::encode(region));
  region_updates_ = map.updates;
}

void LiveView::poll_window() {
  while (auto m = channel_->receive(0)) {
    if (m->type == viewer::MessageType::keys) *keys_ = viewer::decode_keys(m->payload);
  }
  if (channel_->closed() && !told_closed_) {
    told_closed_ = true;
    keys_->reset();  // a closed window holds no keys
    std::cerr << "\nthe viewer window was closed: stopping at the next step\n";
    request_stop();
  }
}

void LiveView::add_frame() {
  poll_window();
  if (channel_->closed()) return;
  send_region();
  // at most the control rate in real time: a faster run's other states would not be drawn, and
  // each message wakes the window's process, which takes a core from a 2-worker learner
  const auto now = std::chrono::steady_clock::now();
  if (now - last_sent_ < frame_interval_) return;
  last_sent_ = now;
  viewer::Frame f = current_frame();
  if (channel_->send(viewer::MessageType::frame, viewer::encode(f), /*droppable=*/true)) {
    ++frames_sent_;
  }
}

viewer::Frame LiveView::current_frame() const {
  const mjModel* model = world_.resource<MujocoScene>().model.get();
  const mjData* data = world_.components<SimState>()[0].data.get();
  viewer::Frame f;
  f.tick = world_.tick();
  f.qpos.assign(data->qpos, data->qpos + model->nq);
  for (int b = 0; b < model->nmocap; ++b) {
    f.mocap.insert(f.mocap.end(), data->mocap_pos + 3 * b, data->mocap_pos + 3 * b + 3);
    f.mocap.insert(f.mocap.end(), data->mocap_quat + 4 * b, data->mocap_quat + 4 * b + 4);
  }
  std::ostringstream names, values;
  names << "step\n";
  values << f.tick << "\n";
  if (world_.has<EpisodeClock>()) {
    const EpisodeClock& clock = world_.components<EpisodeClock>()[0];
    names << "episode\n";
    values << clock.episode << " (step " << clock.step << ")\n";
  }
  if (world_.has<EpisodeLog>()) {
    const std::vector<EpisodeRecord>& records = world_.resource<EpisodeLog>().records;
    std::size_t n = 0, successes = 0;
    std::int64_t steps = 0, takeovers = 0;
    const EpisodeRecord* last = nullptr;
    for (auto it = records.rbegin(); it != records.rend() && n < kRollingEpisodes; ++it) {
      if (it->entity != 0) continue;
      if (last == nullptr) last = &*it;
      ++n;
      successes += it->success ? 1 : 0;
      steps += it->length;
      takeovers += it->takeover_steps;
    }
    names << "last episode\n";
    values << (last == nullptr
                   ? "-"
                   : (last->success ? std::string("success")
                                    : std::string("failure (") + to_string(last->event) + ")"))
           << "\n";
    if (n > 0) {
      names << "success, last " << n << "\n"
            << "operator, last " << n << "\n";
      values << percent(static_cast<double>(successes) / static_cast<double>(n)) << "\n"
             << percent(steps > 0 ? static_cast<double>(takeovers) / static_cast<double>(steps)
                                  : 0.0)
             << " of steps\n";
    }
  }
  if (world_.has<Intervention>()) f.takeover = world_.components<Intervention>()[0].takeover;
  if (world_.has<SafetyStatus>()) {
    const SafetyStatus& s = world_.components<SafetyStatus>()[0];
    names << "unsafe\n";
    values << (s.unsafe ? std::string("yes (") + to_string(s.reason) + ")" : std::string("no"))
           << "\n";
  }
  f.status = names.str();
  f.status_values = values.str();
  return f;
}

void LiveView::finish() {
  poll_window();
  std::cerr << "--view: " << frames_sent_ << " frames sent to the window, " << channel_->dropped()
            << " dropped while it was busy\n";
  if (channel_->closed()) {
    if (!screenshot_.empty()) {
      throw RuntimeError("--screenshot: the viewer window was closed before the end");
    }
    return;
  }
  if (screenshot_.empty()) return;
  // the last frame must reach the window whole, then the picture is taken of it
  const viewer::Frame last = current_frame();
  channel_->flush(10000);
  channel_->send(viewer::MessageType::frame, viewer::encode(last));
  channel_->send(viewer::MessageType::screenshot, viewer::text_payload(screenshot_));
  channel_->flush(10000);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  for (;;) {
    const auto m = channel_->receive(100);
    if (m && m->type == viewer::MessageType::screenshot_done) {
      const std::string error = viewer::payload_text(m->payload);
      if (!error.empty()) throw RuntimeError("--screenshot: " + error);
      break;
    }
    if (channel_->closed() || std::chrono::steady_clock::now() > deadline) {
      throw RuntimeError("--screenshot: the viewer window did not answer");
    }
  }
  // the state the picture shows, so that it can be checked or drawn again
  std::ostringstream json;
  json.precision(17);
  json << "{\"tick\": " << last.tick << ", \"qpos\": [";
  for (std::size_t i = 0; i < last.qpos.size(); ++i) json << (i ? ", " : "") << last.qpos[i];
  json << "], \"mocap\": [";
  for (std::size_t i = 0; i < last.mocap.size(); ++i) json << (i ? ", " : "") << last.mocap[i];
  json << "]}\n";
  write_file_atomically(screenshot_ + ".json", json.str());
}

void check_view_request(bool view, const std::string& screenshot) {
  if (!view && !screenshot.empty()) {
    throw UsageError("--screenshot is a picture of the --view window: add --view");
  }
  const char* display = std::getenv("DISPLAY");
  if (view && (display == nullptr || *display == '\0')) {
    throw UsageError(
        "--view opens a window on the X display that DISPLAY names, and DISPLAY is not set (on a "
        "machine without a screen: xvfb-run -a ohprl ..., or leave out --view)");
  }
}

void check_keyboard_has_window(const Pipeline& pipeline, bool view) {
  if (view) return;
  for (std::size_t i = 0; i < pipeline.schedule->size(); ++i) {
    if (pipeline.schedule->entry(i).type == "keyboard_operator") {
      throw UsageError(pipeline.source + ": its keyboard_operator ('" +
                       pipeline.schedule->entry(i).name +
                       "') reads the keys pressed in the viewer window: run with --view");
    }
  }
}

std::unique_ptr<LiveView> open_live_view(bool view, World& world, const std::string& title,
                                         const std::string& screenshot) {
  check_view_request(view, screenshot);
  if (!view) {
    if (world.has<KeyboardDevice>() && world.resource<KeyboardDevice>().source == nullptr) {
      throw UsageError(
          "the pipeline's keyboard_operator reads the keys pressed in the viewer "
          "window: run with --view");
    }
    return nullptr;
  }
  return std::make_unique<LiveView>(world, title, screenshot);
}

}  // namespace ohprl::sessions

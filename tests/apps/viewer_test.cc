// The viewer window (`--view`) under Xvfb: after 100 steps its screenshot shows the arm where the
// model puts it for the state the run reports (compared with an offscreen picture of that state
// and of the arm moved elsewhere), the unsafe region is drawn, closing the window stops a
// training run with its checkpoint (exit 130), `ohprl eval --view` shows that checkpoint, and
// without DISPLAY the error names it. Needs
// Xvfb and the viewer (libglfw3-dev), and xdotool for the keys; skipped without them unless
// OHPRL_VIEW_TEST=required (CI). A key held in the window (xdotool, through the X server) is a
// takeover of the keyboard operator, the person's pipeline keeps its pace, and a mouse drag
// turns the camera.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "systems/sim/scene_renderer.h"
#include "tests/support/shell_command.h"

namespace {

namespace fs = std::filesystem;
using ohprl::testing::run_command;

const std::string kViewer = fs::path(OHPRL_BINARY).parent_path().string() + "/ohprl-viewer";

bool required() {
  const char* v = std::getenv("OHPRL_VIEW_TEST");
  return v != nullptr && std::string(v) == "required";
}

// An X server of its own: Xvfb picks a free display and writes its number to a pipe.
class VirtualDisplay {
 public:
  VirtualDisplay() {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      const int devnull = ::open("/dev/null", O_WRONLY);
      ::dup2(devnull, STDOUT_FILENO);
      ::dup2(devnull, STDERR_FILENO);
      ::close(fds[0]);
      const std::string fd = std::to_string(fds[1]);
      ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1024x768x24", "-nolisten",
               "tcp", static_cast<char*>(nullptr));
      ::_exit(99);
    }
    ::close(fds[1]);
    // the number, then a newline: read both (Xvfb dies when its second write finds no reader)
    std::string text;
    pollfd p{fds[0], POLLIN, 0};
    char c = 0;
    while (text.find('\n') == std::string::npos && ::poll(&p, 1, 20000) == 1 &&
           ::read(fds[0], &c, 1) == 1) {
      text += c;
    }
    if (text.find('\n') != std::string::npos)
      display_ = ":" + std::to_string(std::atoi(text.c_str()));
    reader_ = fds[0];
  }
  ~VirtualDisplay() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
    if (reader_ >= 0) ::close(reader_);
  }
  [[nodiscard]] const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  int reader_ = -1;
  std::string display_;
};

class Viewer : public ::testing::Test {
 protected:
  void SetUp() override {
    const bool have =
        ::access(kViewer.c_str(), X_OK) == 0 && run_command("command -v Xvfb").code == 0;
    if (!have) {
      if (required())
        FAIL() << "OHPRL_VIEW_TEST=required, but Xvfb or " << kViewer << " is missing";
      GTEST_SKIP() << "no Xvfb or no viewer in this build (libglfw3-dev)";
    }
    dir_ = (fs::temp_directory_path() / ("ohprl-view-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    x_ = std::make_unique<VirtualDisplay>();
    ASSERT_FALSE(x_->display().empty()) << "Xvfb did not start";
  }
  void TearDown() override {
    x_.reset();
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  [[nodiscard]] std::string ohprl(const std::string& args) const {
    return "DISPLAY=" + x_->display() + " " + OHPRL_BINARY + " " + args;
  }
  std::string dir_;
  std::unique_ptr<VirtualDisplay> x_;
};

// the numbers of the JSON array after "key": in the screenshot's state file
std::vector<double> json_array(const std::string& text, const std::string& key) {
  const auto at = text.find("\"" + key + "\": [");
  if (at == std::string::npos) return {};
  std::istringstream in(text.substr(text.find('[', at) + 1));
  std::vector<double> values;
  for (double v; in >> v;) {
    values.push_back(v);
    char separator = 0;
    in >> separator;
    if (separator == ']') break;
  }
  return values;
}

// Press Bell's scene drawn offscreen from the front camera, in a state a screenshot reports
class PressBellScene {
 public:
  PressBellScene() {
    char error[1000] = "";
    model_ =
        mj_loadXML(OHPRL_SOURCE_DIR "/assets/tasks/press_bell.xml", nullptr, error, sizeof(error));
    if (model_ == nullptr) throw std::runtime_error(error);
    data_ = mj_makeData(model_);
  }
  ~PressBellScene() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  PressBellScene(const PressBellScene&) = delete;
  PressBellScene& operator=(const PressBellScene&) = delete;
  [[nodiscard]] std::size_t nq() const { return static_cast<std::size_t>(model_->nq); }
  [[nodiscard]] cv::Mat front(const std::vector<double>& qpos) {
    mju_copy(data_->qpos, qpos.data(), model_->nq);
    mj_forward(model_, data_);
    ohprl::SceneRenderer renderer(model_, 640, 480);
    std::vector<unsigned char> rgb;
    renderer.render(data_, "front", rgb);
    return cv::Mat(480, 640, CV_8UC3, rgb.data()).clone();
  }

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

// the joint positions a screenshot's state file reports
std::vector<double> screenshot_qpos(const std::string& shot) {
  std::ifstream in(shot + ".json");
  std::stringstream state;
  state << in.rdbuf();
  return json_array(state.str(), "qpos");
}

// `ohprl ARGS` on the display, its output discarded
pid_t start_ohprl(const std::string& display, const std::vector<std::string>& args) {
  const pid_t child = ::fork();
  if (child == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, STDOUT_FILENO);
    ::dup2(devnull, STDERR_FILENO);
    ::setenv("DISPLAY", display.c_str(), 1);
    std::vector<char*> argv{const_cast<char*>("ohprl")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(OHPRL_BINARY, argv.data());
    ::_exit(99);
  }
  return child;
}

// the run's window: its child process ohprl-viewer, waited for up to a minute; -1 if none
pid_t window_of(pid_t run) {
  const std::string children =
      "/proc/" + std::to_string(run) + "/task/" + std::to_string(run) + "/children";
  for (int i = 0; i < 1200; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::ifstream list(children);
    for (pid_t p; list >> p;) {
      std::ifstream comm("/proc/" + std::to_string(p) + "/comm");
      std::string name;
      comm >> name;
      if (name == "ohprl-viewer") return p;
    }
  }
  return -1;
}

cv::Mat read_rgb(const std::string& png) {
  cv::Mat image = cv::imread(png, cv::IMREAD_COLOR);
  if (!image.empty()) cv::cvtColor(image, image, cv::COLOR_BGR2RGB);
  return image;
}

int difference(const cv::Vec3b& a, const cv::Vec3b& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

bool in_overlay(int x, int y) {  // the text the window draws over the scene
  return (x < 280 && y < 150) || (x > 320 && y > 440);
}

TEST_F(Viewer, TheScreenshotShowsTheArmWhereTheModelPutsIt) {
  const std::string shot = dir_ + "/shot.png";
  const auto r = run_command(ohprl("run " OHPRL_SOURCE_DIR "/pipelines/tasks/press_bell.yaml "
                                   "--policy expert --ticks 100 --view --screenshot " +
                                   shot + " --out " + dir_ + "/run"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(ohprl::testing::read_whole_file(shot + ".json").find("\"tick\": 100"),
            std::string::npos);
  const std::vector<double> qpos = screenshot_qpos(shot);
  PressBellScene scene;
  ASSERT_EQ(qpos.size(), scene.nq());
  const cv::Mat expected = scene.front(qpos);
  std::vector<double> moved = qpos;
  moved[0] += 0.9;  // the arm turned away about its base and folded: its pixels move
  moved[1] -= 0.5;
  const cv::Mat elsewhere = scene.front(moved);

  const cv::Mat seen = read_rgb(shot);
  ASSERT_FALSE(seen.empty());
  ASSERT_EQ(seen.cols, 640);
  ASSERT_EQ(seen.rows, 480);

  // where the arm is in one state and not in the other, the window must look like the model's
  // state, not like the arm moved elsewhere
  long long mask = 0, to_expected = 0, to_elsewhere = 0, tinted = 0, unlike = 0;
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      if (in_overlay(x, y)) continue;
      const cv::Vec3b s = seen.at<cv::Vec3b>(y, x);
      const cv::Vec3b e = expected.at<cv::Vec3b>(y, x);
      const cv::Vec3b o = elsewhere.at<cv::Vec3b>(y, x);
      if (difference(s, e) > 90) ++unlike;
      if (difference(e, o) > 90) {
        ++mask;
        to_expected += difference(s, e);
        to_elsewhere += difference(s, o);
      } else if (s[0] > e[0] + 15 && s[2] + 15 < e[2]) {
        ++tinted;  // redder and less blue than the bare scene: the unsafe region drawn over it
      }
    }
  }
  ASSERT_GT(mask, 3000) << "the two states barely differ on screen";
  EXPECT_LT(to_expected, to_elsewhere / 4)
      << "the window's arm pixels: " << to_expected / mask << " per pixel from the model's state, "
      << to_elsewhere / mask << " from the arm moved elsewhere";
  EXPECT_GT(tinted, 1000) << "the unsafe region is not drawn";
  // nobody moved the camera: the window is the front camera's picture (the region's tint is
  // faint), which the mouse test below relies on
  EXPECT_LT(unlike, 640 * 480 / 50);
}

TEST_F(Viewer, ClosingTheWindowStopsTrainingWithItsCheckpointWhichEvaluatesInAWindow) {
  const std::string out = dir_ + "/train";
  const pid_t child =
      start_ohprl(x_->display(), {"train", OHPRL_SOURCE_DIR "/pipelines/press_bell.yaml", "--ticks",
                                  "100000", "--demos", "1", "--view", "--out", out});
  const pid_t window = window_of(child);
  ASSERT_GT(window, 0) << "the training run opened no window";
  std::this_thread::sleep_for(std::chrono::seconds(2));  // training under way
  ::kill(window, SIGTERM);  // the viewer closes its window as its close button does
  int status = 0;
  for (int i = 0; i < 1200; ++i) {  // a minute at most
    if (::waitpid(child, &status, WNOHANG) == child) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (i == 1199) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      FAIL() << "the run did not stop when its window closed";
    }
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(fs::exists(out + "/checkpoint.safetensors"));
  EXPECT_TRUE(fs::exists(out + "/summary.json"));
  // the checkpoint evaluates in a window too
  const auto eval = run_command(ohprl("eval " + out +
                                      "/checkpoint.safetensors --episodes 1 --view "
                                      "--screenshot " +
                                      dir_ + "/eval.png --out " + dir_ + "/eval"));
  EXPECT_EQ(eval.code, 0) << eval.output;
  EXPECT_TRUE(fs::exists(dir_ + "/eval.png"));
  EXPECT_NE(eval.output.find("frames sent to the window"), std::string::npos) << eval.output;
}

TEST_F(Viewer, AKeyHeldIsATakeoverOfTheKeyboardOperatorAndADragTurnsTheCamera) {
  if (run_command("command -v xdotool").code != 0) {
    if (required()) FAIL() << "OHPRL_VIEW_TEST=required, but xdotool is missing";
    GTEST_SKIP() << "no xdotool to press keys";
  }
  // the person's pipeline at 20 steps a second: 150 steps, the first episode 100 of them
  const std::string out = dir_ + "/keys";
  const std::string shot = out + ".png";
  const auto started = std::chrono::steady_clock::now();
  const pid_t run =
      start_ohprl(x_->display(), {"train", OHPRL_SOURCE_DIR "/pipelines/press_bell_keyboard.yaml",
                                  "--ticks", "150", "--demos", "1", "--view", "--set",
                                  "run.steps_per_second=20", "--screenshot", shot, "--out", out});
  ASSERT_GT(window_of(run), 0) << "no window";
  // space (hold still) held for 3 s of the first episode's 5, through the X server to the window
  const std::string x = "DISPLAY=" + x_->display() + " xdotool ";
  std::string id;
  for (int i = 0; i < 100 && id.empty(); ++i) {
    id = run_command(x + "search --name 'ohprl train' 2>/dev/null | head -1").output;
    if (id.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_FALSE(id.empty());
  id = id.substr(0, id.find('\n'));
  // the window may be found before it is mapped (and can take focus): try for a few seconds
  bool focused = false;
  for (int i = 0; i < 50 && !focused; ++i) {
    focused = run_command(x + "windowfocus --sync " + id).code == 0;
    if (!focused) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(focused) << "xdotool could not give the window the focus";
  ASSERT_EQ(run_command(x + "keydown space").code, 0);
  std::this_thread::sleep_for(std::chrono::seconds(3));
  ASSERT_EQ(run_command(x + "keyup space").code, 0);
  // and a drag with the left button turns the camera away from the front view
  ASSERT_EQ(run_command(x + "mousemove --window " + id +
                        " 320 240 mousedown 1 mousemove_relative "
                        "--sync 120 0 mousemove_relative --sync 120 40 mouseup 1")
                .code,
            0);
  int status = 0;
  ::waitpid(run, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_GT(took, 7.0) << "150 steps at 20 a second take 7.5 s at least";
  // metrics.csv: the first episode's takeover steps and segments (columns 8 and 9)
  std::ifstream metrics(out + "/metrics.csv");
  std::string header, row;
  std::getline(metrics, header);
  std::getline(metrics, row);
  std::vector<std::string> cells;
  std::stringstream line(row);
  for (std::string c; std::getline(line, c, ',');) cells.push_back(c);
  ASSERT_GE(cells.size(), 9u) << row;
  EXPECT_GE(std::stoi(cells[7]), 40) << "takeover steps of 100: " << row;
  EXPECT_LE(std::stoi(cells[7]), 80) << "takeover steps of 100: " << row;
  EXPECT_EQ(std::stoi(cells[8]), 1) << "one key held is one takeover: " << row;

  // the window's last picture is not the front camera's any more
  const std::vector<double> qpos = screenshot_qpos(shot);
  PressBellScene scene;
  ASSERT_EQ(qpos.size(), scene.nq());
  const cv::Mat front = scene.front(qpos);
  const cv::Mat seen = read_rgb(shot);
  ASSERT_FALSE(seen.empty());
  long long changed = 0;
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      if (!in_overlay(x, y) &&
          difference(seen.at<cv::Vec3b>(y, x), front.at<cv::Vec3b>(y, x)) > 90) {
        ++changed;
      }
    }
  }
  EXPECT_GT(changed, 640 * 480 / 10) << "the mouse did not move the camera: " << changed;
}

TEST(ViewerWithoutDisplay, TheErrorNamesDisplayNoViewOpensNoDisplayAndTheKeyboardNeedsTheWindow) {
  const std::string out =
      (fs::temp_directory_path() / ("ohprl-noview-" + std::to_string(::getpid()))).string();
  fs::remove_all(out);
  const auto r = run_command("env -u DISPLAY " OHPRL_BINARY " run " OHPRL_SOURCE_DIR
                             "/pipelines/tasks/press_bell.yaml --policy expert --ticks 5 --view "
                             "--out " +
                             out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("DISPLAY"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "refused before it wrote anything";
  // no --view: a display that does not exist is never touched
  const auto plain = run_command("DISPLAY=:999 " OHPRL_BINARY " run " OHPRL_SOURCE_DIR
                                 "/pipelines/tasks/press_bell.yaml --policy expert --ticks 5 "
                                 "--out " +
                                 out);
  EXPECT_EQ(plain.code, 0) << plain.output;
  fs::remove_all(out);
  // the keyboard operator without the window is refused before demonstrations are recorded
  const auto keys = run_command(
      OHPRL_BINARY " train " OHPRL_SOURCE_DIR "/pipelines/press_bell_keyboard.yaml --out " + out);
  EXPECT_EQ(keys.code, 2) << keys.output;
  EXPECT_NE(keys.output.find("run with --view"), std::string::npos) << keys.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

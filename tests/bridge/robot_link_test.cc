// The robot protocol over ZeroMQ on loopback, ephemeral ports, a server thread around a fake
// arm: requests answered across a socket; a client killed mid-episode (the
// server's watchdog holds the arm, then a new client takes over); a request with no server
// times out instead of waiting; a server asked to bind a non-loopback address without keys
// refuses; with CURVE, a client without the server's key or with a key the server does not list
// gets no answer, a listed one does; keys written by `ohprl keys` read back, a bad one refused.
#include "bridge/robot_link.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "tests/bridge/fake_robot.h"

namespace ohprl::bridge {
namespace {

using namespace std::chrono_literals;
using testing::FakeRobot;

// a server on its own thread for the test's lifetime
class ServerThread {
 public:
  explicit ServerThread(ServerLimits limits = {}, const ServerKeys* keys = nullptr)
      : core(robot, limits), socket(core, "tcp://127.0.0.1:0", keys) {
    thread_ = std::thread([this] { socket.serve(stop_); });
  }
  ~ServerThread() {
    stop_ = true;
    thread_.join();
  }
  FakeRobot robot;
  RobotServerCore core;
  RobotServerSocket socket;

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

ImpedanceTarget toward(double x, double y, double z) {
  return {1, {x, y, z, 1, 0, 0, 0}, {2000, 2000, 2000, 150, 150, 150}};
}

TEST(RobotLink, RequestsAreAnsweredOverLoopback) {
  ServerThread server;
  ASSERT_NE(server.socket.endpoint().find("tcp://127.0.0.1:"), std::string::npos);
  RobotClient client(server.socket.endpoint(), 2000ms);
  const std::optional<Message> hello = client.request(Hello{kProtocolMajor, kProtocolMinor, "t"});
  ASSERT_TRUE(hello.has_value());
  EXPECT_EQ(std::get<HelloReply>(*hello).robot.name, "fake");
  const std::optional<Message> state = client.request(StateRequest{});
  ASSERT_TRUE(state.has_value());
  EXPECT_DOUBLE_EQ(std::get<RobotState>(*state).tcp_pose[2], 0.2);
  const std::optional<Message> reply = client.request(toward(0.5, 0.0, -1.0));
  ASSERT_TRUE(reply.has_value());
  EXPECT_TRUE(std::get<Reply>(*reply).clipped) << "below the table: clipped on the far side";
}

TEST(RobotLink, AClientKilledMidEpisodeLeavesTheArmHeldAndANewOneTakesOver) {
  ServerLimits limits;
  limits.watchdog_s = 0.2;
  ServerThread server(limits);
  {
    RobotClient client(server.socket.endpoint(), 2000ms);
    ASSERT_TRUE(client.request(toward(0.52, 0.0, 0.2)).has_value());
  }  // the client is gone without a word
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (server.core.watchdog_trips() == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(server.core.watchdog_trips(), 1);
  EXPECT_TRUE(server.core.holding());
  RobotClient next(server.socket.endpoint(), 2000ms);
  const std::optional<Message> reply = next.request(toward(0.5, 0.0, 0.2));
  ASSERT_TRUE(reply.has_value());
  EXPECT_TRUE(std::get<Reply>(*reply).ok);
  EXPECT_FALSE(server.core.holding());
}

TEST(RobotLink, ARequestWithNoServerTimesOutInsteadOfWaiting) {
  // a port with nobody on it: a server bound and closed again
  std::string endpoint;
  {
    FakeRobot robot;
    RobotServerCore core(robot, {});
    RobotServerSocket socket(core, "tcp://127.0.0.1:0");
    endpoint = socket.endpoint();
  }
  RobotClient client(endpoint, 150ms);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(client.request(StateRequest{}).has_value());
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_GE(waited, 140ms);
  EXPECT_LT(waited, 3s);
}

TEST(RobotLink, AServerRefusesToBindAnAddressOtherThanLoopback) {
  FakeRobot robot;
  RobotServerCore core(robot, {});
  try {
    RobotServerSocket socket(core, "tcp://0.0.0.0:0");
    ADD_FAILURE() << "bound 0.0.0.0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("CURVE"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(is_loopback("tcp://localhost:5600"));
  EXPECT_FALSE(is_loopback("tcp://10.0.0.2:5600"));
}

// A TCP relay on loopback between a client and a server, for the network's faults: while
// `stalled` it holds every byte back (a link that stops delivering: a pulled cable, a wedged
// switch) and forwards them when it resumes, late.
class StallingProxy {
 public:
  explicit StallingProxy(int target_port) : target_(target_port) {
    listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    ::bind(listener_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::listen(listener_, 8);
    socklen_t size = sizeof a;
    ::getsockname(listener_, reinterpret_cast<sockaddr*>(&a), &size);
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this] { run(); });
  }
  ~StallingProxy() {
    stop_ = true;
    thread_.join();
    for (int fd : fds_) ::close(fd);
    ::close(listener_);
  }
  [[nodiscard]] std::string endpoint() const { return "tcp://127.0.0.1:" + std::to_string(port_); }
  std::atomic<bool> stalled{false};

 private:
  void run() {
    std::vector<std::pair<int, int>> pairs;  // (from, to), both directions of each connection
    while (!stop_.load()) {
      std::vector<pollfd> polls{{listener_, POLLIN, 0}};
      for (const auto& [from, to] : pairs) polls.push_back({from, POLLIN, 0});
      ::poll(polls.data(), polls.size(), 10);
      if ((polls[0].revents & POLLIN) != 0) {
        const int client = ::accept(listener_, nullptr, nullptr);
        const int server = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = htons(static_cast<std::uint16_t>(target_));
        ::connect(server, reinterpret_cast<sockaddr*>(&a), sizeof a);
        pairs.push_back({client, server});
        pairs.push_back({server, client});
        fds_.push_back(client);
        fds_.push_back(server);
      }
      if (stalled.load()) continue;  // nothing moves: the bytes wait in the kernel's buffers
      for (std::size_t i = 0; i + 1 < polls.size(); ++i) {  // the pairs polled (not one new)
        if ((polls[i + 1].revents & POLLIN) == 0) continue;
        char buffer[65536];
        const ssize_t n = ::read(pairs[i].first, buffer, sizeof buffer);
        if (n > 0) (void)::write(pairs[i].second, buffer, static_cast<std::size_t>(n));
      }
    }
  }
  int target_, listener_ = -1, port_ = 0;
  std::vector<int> fds_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(RobotLink, ALinkThatStallsTimesOutTheRequestAndTheArmIsHeldThenItRecovers) {
  ServerLimits limits;
  limits.watchdog_s = 0.2;
  ServerThread server(limits);
  const std::string at = server.socket.endpoint();
  StallingProxy proxy(std::stoi(at.substr(at.rfind(':') + 1)));
  RobotClient client(proxy.endpoint(), 300ms);
  ASSERT_TRUE(client.request(toward(0.52, 0.0, 0.2)).has_value()) << "through the relay";
  proxy.stalled = true;
  EXPECT_FALSE(client.request(toward(0.53, 0.0, 0.2)).has_value()) << "no reply while stalled";
  std::this_thread::sleep_for(300ms);
  EXPECT_TRUE(server.core.holding()) << "the server heard nothing and held the arm";
  proxy.stalled = false;
  // the held-back request arrives late (its reply goes to the client's old socket, dropped);
  // the client's next request, on its new socket, is answered
  std::optional<Message> reply;
  for (int attempt = 0; attempt < 5 && !reply; ++attempt) reply = client.request(StateRequest{});
  ASSERT_TRUE(reply.has_value()) << "the link did not recover";
  EXPECT_NO_THROW((void)std::get<RobotState>(*reply));
}

TEST(RobotLink, WithCurveOnlyAListedClientThatKnowsTheServersKeyIsAnswered) {
  const CurveKeyPair server_pair = make_curve_keypair(), listed = make_curve_keypair(),
                     unlisted = make_curve_keypair();
  const ServerKeys keys{server_pair, {listed.public_key}};
  ServerThread server({}, &keys);
  const std::string at = server.socket.endpoint();
  const ClientKeys good{listed, server_pair.public_key};
  RobotClient client(at, 2000ms, &good);
  const std::optional<Message> hello = client.request(Hello{});
  ASSERT_TRUE(hello.has_value()) << "the listed client was not answered";
  EXPECT_EQ(std::get<HelloReply>(*hello).robot.name, "fake");
  // a key the server does not list; the server's key wrong; no CURVE at all
  const ClientKeys stranger{unlisted, server_pair.public_key};
  const ClientKeys wrong_server{listed, unlisted.public_key};
  RobotClient a(at, 300ms, &stranger), b(at, 300ms, &wrong_server), c(at, 300ms);
  EXPECT_FALSE(a.request(StateRequest{}).has_value());
  EXPECT_FALSE(b.request(StateRequest{}).has_value());
  EXPECT_FALSE(c.request(StateRequest{}).has_value());
  EXPECT_EQ(server.robot.targets, 0);
}

TEST(CurveKeys, WrittenPairsReadBackAndANonKeyIsRefusedWithItsFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("ohprl-keys-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const CurveKeyPair pair = make_curve_keypair();
  write_curve_keypair(dir.string(), "learner", pair);
  EXPECT_EQ(read_curve_key((dir / "learner.pub").string()), pair.public_key);
  EXPECT_EQ(read_curve_key((dir / "learner.key").string()), pair.secret_key);
  EXPECT_EQ(fs::status(dir / "learner.key").permissions() & fs::perms::others_read,
            fs::perms::none);
  EXPECT_THROW(write_curve_keypair(dir.string(), "learner", pair), std::invalid_argument)
      << "keys were overwritten";
  std::ofstream(dir / "bad.pub") << "# a comment\nnot-a-key\n";
  try {
    (void)read_curve_key((dir / "bad.pub").string());
    ADD_FAILURE() << "read a non-key";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.pub:2: not a CURVE key"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ohprl::bridge

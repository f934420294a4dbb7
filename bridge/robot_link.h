// The robot protocol over ZeroMQ (docs/robot-protocol.md, "Transport"): a server's ROUTER socket
// answering every client's requests through its RobotServerCore, and a client's DEALER socket
// with one request in flight and a deadline on each. With CURVE keys (bridge/curve_keys.h, from
// `ohprl keys`) every message is encrypted and the server lets in only the clients it lists;
// without keys it binds loopback only, and another address is refused with the reason.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "bridge/curve_keys.h"
#include "bridge/robot_protocol.h"
#include "bridge/robot_server_core.h"

namespace ohprl::bridge {

/// Whether `endpoint` ("tcp://HOST:PORT") names this machine's loopback interface.
[[nodiscard]] bool is_loopback(const std::string& endpoint);

class RobotServerSocket {
 public:
  /// Binds `endpoint` (port * or 0: an ephemeral one); throws std::invalid_argument for an
  /// address other than loopback without keys. With `keys`, CURVE: only the listed clients'
  /// handshakes succeed (the others' requests go unanswered).
  RobotServerSocket(RobotServerCore& core, const std::string& endpoint,
                    const ServerKeys* keys = nullptr);
  ~RobotServerSocket();
  RobotServerSocket(const RobotServerSocket&) = delete;
  RobotServerSocket& operator=(const RobotServerSocket&) = delete;

  /// The address it is bound to, the port resolved ("tcp://127.0.0.1:41234").
  [[nodiscard]] const std::string& endpoint() const noexcept { return endpoint_; }
  /// Answers requests (and ticks the watchdog every 10 ms) until `stop` is set.
  void serve(const std::atomic<bool>& stop);

 private:
  struct Sockets;
  RobotServerCore& core_;
  std::unique_ptr<Sockets> sockets_;
  std::string endpoint_;
  std::chrono::steady_clock::time_point start_;
};

class RobotClient {
 public:
  /// With `keys`, CURVE to a server whose public key they name.
  RobotClient(std::string endpoint, std::chrono::milliseconds timeout,
              const ClientKeys* keys = nullptr);
  ~RobotClient();
  RobotClient(const RobotClient&) = delete;
  RobotClient& operator=(const RobotClient&) = delete;

  /// The server's reply, or nothing when none came within the timeout: the socket is then
  /// made anew, so that a late reply is never taken for the next request's. A reply that does
  /// not decode throws ProtocolError.
  [[nodiscard]] std::optional<Message> request(const Message& message);

 private:
  void connect();
  struct Sockets;
  std::string endpoint_;
  std::chrono::milliseconds timeout_;
  std::optional<ClientKeys> keys_;
  std::unique_ptr<Sockets> sockets_;
};

}  // namespace ohprl::bridge

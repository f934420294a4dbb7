#include "bridge/robot_link.h"

#include <stdexcept>
#include <vector>
#include <zmq.hpp>

namespace ohprl::bridge {

bool is_loopback(const std::string& endpoint) {
  for (const char* host : {"tcp://127.0.0.1:", "tcp://localhost:", "tcp://[::1]:"}) {
    if (endpoint.rfind(host, 0) == 0) return true;
  }
  return false;
}

struct RobotServerSocket::Sockets {
  zmq::context_t context{1};
  zmq::socket_t router{context, zmq::socket_type::router};
};

RobotServerSocket::RobotServerSocket(RobotServerCore& core, const std::string& endpoint)
    : core_(core), sockets_(std::make_unique<Sockets>()), start_(std::chrono::steady_clock::now()) {
  if (!is_loopback(endpoint)) {
    throw std::invalid_argument(
        "robot server: binding " + endpoint +
        " would let anyone who reaches it move the arm, and CURVE keys are not built yet: bind "
        "tcp://127.0.0.1:PORT");
  }
  std::string address = endpoint;
  if (address.size() > 2 && address.compare(address.size() - 2, 2, ":0") == 0) {
    address.replace(address.size() - 1, 1, "*");  // ZeroMQ's ephemeral port
  }
  sockets_->router.set(zmq::sockopt::linger, 0);
  sockets_->router.bind(address);
  endpoint_ = sockets_->router.get(zmq::sockopt::last_endpoint);
}

RobotServerSocket::~RobotServerSocket() = default;

void RobotServerSocket::serve(const std::atomic<bool>& stop) {
  const auto now = [this] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  };
  while (!stop.load()) {
    zmq::pollitem_t item{sockets_->router.handle(), 0, ZMQ_POLLIN, 0};
    zmq::poll(&item, 1, std::chrono::milliseconds(10));
    core_.tick(now());
    if ((item.revents & ZMQ_POLLIN) == 0) continue;
    // [client identity, request]; anything else is dropped: a client that speaks another
    // framing gets no reply and its request timeout says so
    std::vector<zmq::message_t> parts;
    do {
      zmq::message_t part;
      if (!sockets_->router.recv(part, zmq::recv_flags::dontwait)) break;
      parts.push_back(std::move(part));
    } while (sockets_->router.get(zmq::sockopt::rcvmore));
    if (parts.size() != 2) continue;
    const std::vector<std::uint8_t> reply =
        core_.handle(parts[1].data<std::uint8_t>(), parts[1].size(), now());
    sockets_->router.send(parts[0], zmq::send_flags::sndmore);
    sockets_->router.send(zmq::buffer(reply), zmq::send_flags::none);
  }
}

struct RobotClient::Sockets {
  zmq::context_t context{1};
  zmq::socket_t dealer{context, zmq::socket_type::dealer};
};

RobotClient::RobotClient(std::string endpoint, std::chrono::milliseconds timeout)
    : endpoint_(std::move(endpoint)), timeout_(timeout) {
  connect();
}

RobotClient::~RobotClient() = default;

void RobotClient::connect() {
  sockets_ = std::make_unique<Sockets>();
  sockets_->dealer.set(zmq::sockopt::linger, 0);
  sockets_->dealer.connect(endpoint_);
}

std::optional<Message> RobotClient::request(const Message& message) {
  const std::vector<std::uint8_t> bytes = encode(message);
  sockets_->dealer.send(zmq::buffer(bytes), zmq::send_flags::none);
  zmq::pollitem_t item{sockets_->dealer.handle(), 0, ZMQ_POLLIN, 0};
  zmq::poll(&item, 1, timeout_);
  if ((item.revents & ZMQ_POLLIN) == 0) {
    connect();  // a fresh socket: the late reply, if it comes, goes nowhere
    return std::nullopt;
  }
  zmq::message_t reply;
  (void)sockets_->dealer.recv(reply, zmq::recv_flags::none);
  return decode(reply.data<std::uint8_t>(), reply.size());
}

}  // namespace ohprl::bridge

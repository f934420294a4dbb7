#include "bridge/robot_link.h"

#include <algorithm>
#include <stdexcept>
#include <thread>
#include <vector>
#include <zmq.hpp>

namespace ohprl::bridge {

bool is_loopback(const std::string& endpoint) {
  for (const char* host : {"tcp://127.0.0.1:", "tcp://localhost:", "tcp://[::1]:"}) {
    if (endpoint.rfind(host, 0) == 0) return true;
  }
  return false;
}

namespace {

void set_key(zmq::socket_t& socket, int option, const std::string& z85) {
  if (zmq_setsockopt(socket.handle(), option, z85.data(), z85.size()) != 0) {
    throw std::invalid_argument(std::string("a CURVE key ZeroMQ refused: ") +
                                zmq_strerror(zmq_errno()));
  }
}

// ZeroMQ's authentication handler (ZAP, RFC 27) for one server: a CURVE handshake succeeds only
// for a client whose public key is listed. It answers on its own thread until stopped.
class ZapHandler {
 public:
  ZapHandler(zmq::context_t& context, std::vector<std::string> clients)
      : socket_(context, zmq::socket_type::rep), clients_(std::move(clients)) {
    socket_.bind("inproc://zeromq.zap.01");
    thread_ = std::thread([this] { run(); });
  }
  ~ZapHandler() {
    stop_ = true;
    thread_.join();
  }
  ZapHandler(const ZapHandler&) = delete;
  ZapHandler& operator=(const ZapHandler&) = delete;

 private:
  void run() {
    while (!stop_.load()) {
      zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
      zmq::poll(&item, 1, std::chrono::milliseconds(20));
      if ((item.revents & ZMQ_POLLIN) == 0) continue;
      std::vector<zmq::message_t> request;
      do {
        zmq::message_t part;
        (void)socket_.recv(part, zmq::recv_flags::none);
        request.push_back(std::move(part));
      } while (socket_.get(zmq::sockopt::rcvmore));
      // version, request id, domain, address, identity, mechanism, credentials...
      bool allowed = false;
      if (request.size() >= 7 && request[5].to_string() == "CURVE" && request[6].size() == 32) {
        char z85[41] = {};
        zmq_z85_encode(z85, request[6].data<std::uint8_t>(), 32);
        allowed = std::find(clients_.begin(), clients_.end(), std::string(z85)) != clients_.end();
      }
      const std::string id = request.size() > 1 ? request[1].to_string() : "";
      socket_.send(zmq::str_buffer("1.0"), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(id), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(std::string(allowed ? "200" : "400")), zmq::send_flags::sndmore);
      socket_.send(zmq::buffer(std::string(allowed ? "OK" : "not a listed client key")),
                   zmq::send_flags::sndmore);
      socket_.send(zmq::str_buffer(""), zmq::send_flags::sndmore);  // user id
      socket_.send(zmq::str_buffer(""), zmq::send_flags::none);     // metadata
    }
  }
  zmq::socket_t socket_;
  std::vector<std::string> clients_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace

struct RobotServerSocket::Sockets {
  zmq::context_t context{1};
  std::unique_ptr<ZapHandler> zap;  // before the router: it must answer the first handshake
  zmq::socket_t router{context, zmq::socket_type::router};
  ~Sockets() {
    router.close();
    zap.reset();
  }
};

RobotServerSocket::RobotServerSocket(RobotServerCore& core, const std::string& endpoint,
                                     const ServerKeys* keys)
    : core_(core), sockets_(std::make_unique<Sockets>()), start_(std::chrono::steady_clock::now()) {
  if (keys == nullptr && !is_loopback(endpoint)) {
    throw std::invalid_argument(
        "robot server: binding " + endpoint +
        " without CURVE keys would let anyone who reaches it move the arm: bind "
        "tcp://127.0.0.1:PORT, or give the server keys (`ohprl keys`)");
  }
  if (keys != nullptr) {
    if (!is_curve_key(keys->own.secret_key) || !is_curve_key(keys->own.public_key)) {
      throw std::invalid_argument("robot server: its own CURVE keys are not Z85 keys");
    }
    for (const std::string& client : keys->clients) {
      if (!is_curve_key(client)) {
        throw std::invalid_argument("robot server: a client key is not a Z85 key: " + client);
      }
    }
    sockets_->zap = std::make_unique<ZapHandler>(sockets_->context, keys->clients);
    sockets_->router.set(zmq::sockopt::curve_server, 1);
    set_key(sockets_->router, ZMQ_CURVE_SECRETKEY, keys->own.secret_key);
    sockets_->router.set(zmq::sockopt::zap_domain, "ohprl");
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

RobotClient::RobotClient(std::string endpoint, std::chrono::milliseconds timeout,
                         const ClientKeys* keys)
    : endpoint_(std::move(endpoint)), timeout_(timeout) {
  if (keys != nullptr) {
    if (!is_curve_key(keys->own.public_key) || !is_curve_key(keys->own.secret_key) ||
        !is_curve_key(keys->server)) {
      throw std::invalid_argument("robot client: its CURVE keys are not Z85 keys");
    }
    keys_ = *keys;
  }
  connect();
}

RobotClient::~RobotClient() = default;

void RobotClient::connect() {
  sockets_ = std::make_unique<Sockets>();
  sockets_->dealer.set(zmq::sockopt::linger, 0);
  if (keys_) {
    set_key(sockets_->dealer, ZMQ_CURVE_SERVERKEY, keys_->server);
    set_key(sockets_->dealer, ZMQ_CURVE_PUBLICKEY, keys_->own.public_key);
    set_key(sockets_->dealer, ZMQ_CURVE_SECRETKEY, keys_->own.secret_key);
  }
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

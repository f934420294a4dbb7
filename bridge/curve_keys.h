// CURVE keys (ZeroMQ's authentication and encryption, docs/robot-protocol.md): a keypair made
// by libzmq, written as NAME.pub (the public key, to hand out) and NAME.key (the secret one,
// readable by its owner only), and read back with a check that each is a Z85 key.
#pragma once

#include <string>
#include <vector>

namespace ohprl::bridge {

struct CurveKeyPair {
  std::string public_key;  // 40 Z85 characters
  std::string secret_key;
};

/// A fresh keypair; throws std::runtime_error when this libzmq has no CURVE.
[[nodiscard]] CurveKeyPair make_curve_keypair();

/// Writes DIR/NAME.pub and DIR/NAME.key (mode 0600); refuses to overwrite either.
void write_curve_keypair(const std::string& directory, const std::string& name,
                         const CurveKeyPair& keys);

/// The key in a .pub or .key file; throws std::invalid_argument naming the file when it holds
/// no Z85 key.
[[nodiscard]] std::string read_curve_key(const std::string& path);

/// Whether `key` is a 40-character Z85 CURVE key.
[[nodiscard]] bool is_curve_key(const std::string& key);

/// A server's keys: its own pair and the public keys of the clients it lets in.
struct ServerKeys {
  CurveKeyPair own;
  std::vector<std::string> clients;
};
/// A client's keys: its own pair and the server's public key.
struct ClientKeys {
  CurveKeyPair own;
  std::string server;
};

}  // namespace ohprl::bridge

#include "bridge/curve_keys.h"

#include <sys/stat.h>

#include <zmq.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ohprl::bridge {

CurveKeyPair make_curve_keypair() {
  if (zmq_has("curve") == 0) {
    throw std::runtime_error("this libzmq was built without CURVE (it needs libsodium)");
  }
  char public_key[41] = {}, secret_key[41] = {};
  if (zmq_curve_keypair(public_key, secret_key) != 0) {
    throw std::runtime_error(std::string("zmq_curve_keypair: ") + zmq_strerror(zmq_errno()));
  }
  return {public_key, secret_key};
}

bool is_curve_key(const std::string& key) {
  if (key.size() != 40) return false;
  std::uint8_t raw[32];
  return zmq_z85_decode(raw, key.c_str()) != nullptr;
}

void write_curve_keypair(const std::string& directory, const std::string& name,
                         const CurveKeyPair& keys) {
  namespace fs = std::filesystem;
  fs::create_directories(directory);
  const fs::path pub = fs::path(directory) / (name + ".pub");
  const fs::path key = fs::path(directory) / (name + ".key");
  for (const fs::path& p : {pub, key}) {
    if (fs::exists(p)) {
      throw std::invalid_argument(p.string() +
                                  " exists: keys are not overwritten (remove it "
                                  "first if it is to be replaced)");
    }
  }
  // the secret first, made unreadable to others before it holds anything
  {
    std::ofstream(key) << "";
    ::chmod(key.c_str(), 0600);
    std::ofstream out(key);
    out << "# CURVE secret key: keep it on this machine only\n" << keys.secret_key << "\n";
    if (!out) throw std::runtime_error("cannot write " + key.string());
  }
  std::ofstream out(pub);
  out << "# CURVE public key: hand it to the other side\n" << keys.public_key << "\n";
  if (!out) throw std::runtime_error("cannot write " + pub.string());
}

std::string read_curve_key(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (!is_curve_key(line)) {
      throw std::invalid_argument(path + ":" + std::to_string(number) +
                                  ": not a CURVE key (40 Z85 characters, as `ohprl keys` writes)");
    }
    return line;
  }
  throw std::invalid_argument(path + ": holds no key");
}

}  // namespace ohprl::bridge

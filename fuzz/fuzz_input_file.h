// The file readers under fuzzing take paths: each input is written to one file per process (in
// /dev/shm when there is one, so no disk is touched a million times) and read back from there.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace ohprl::fuzz {

inline const std::string& input_path() {
  static const std::string path = [] {
    const char* tmp = std::getenv("TMPDIR");
    const std::string dir = access("/dev/shm", W_OK) == 0    ? "/dev/shm"
                            : tmp != nullptr && *tmp != '\0' ? tmp
                                                             : "/tmp";
    // removed at exit: libFuzzer ends with exit(), which runs atexit handlers
    std::atexit([] { std::remove(input_path().c_str()); });
    return dir + "/ohprl-fuzz-" + std::to_string(getpid()) + ".safetensors";
  }();
  return path;
}

/// Writes the input to this process's file and returns its path; aborts (a harness fault, not a
/// finding) when the file cannot be written.
inline const std::string& write_input(const std::uint8_t* data, std::size_t size) {
  const std::string& path = input_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

}  // namespace ohprl::fuzz

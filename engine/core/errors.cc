#include "engine/core/errors.h"

namespace ohprl {
namespace {

std::string format_config_error(const SourceMark& mark, const std::string& key,
                                const std::string& message) {
  std::string text = mark.to_string() + ": error: ";
  if (!key.empty()) text += key + ": ";
  return text + message;
}

}  // namespace

std::string SourceMark::to_string() const {
  if (line <= 0) return file.empty() ? std::string("<unknown>") : file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

ConfigError::ConfigError(SourceMark mark, std::string key, std::string message)
    : std::runtime_error(format_config_error(mark, key, message)),
      mark_(std::move(mark)),
      key_(std::move(key)),
      message_(std::move(message)) {}

}  // namespace ohprl

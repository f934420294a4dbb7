#include "engine/pipeline/scalar_format.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace ohprl {

std::string format_double(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  if (std::isfinite(value) && text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::optional<double> parse_double(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const char* begin = text.data();
  if (*begin == '+') ++begin;
  double value = 0;
  const auto result = std::from_chars(begin, text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parse_int64(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const char* begin = text.data();
  if (*begin == '+') ++begin;
  std::int64_t value = 0;
  const auto result = std::from_chars(begin, text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<std::uint64_t> parse_uint64(const std::string& text) {
  if (text.empty() || text[0] == '-') return std::nullopt;
  const char* begin = text.data();
  if (*begin == '+') ++begin;
  std::uint64_t value = 0;
  const auto result = std::from_chars(begin, text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<bool> parse_bool(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  return std::nullopt;
}

bool looks_like_non_string(const std::string& text) {
  if (text.empty()) return true;
  static const char* const kSpecial[] = {"true", "false", "True", "False", "TRUE", "FALSE", "yes",
                                         "no",   "Yes",   "No",   "on",    "off",  "null",  "Null",
                                         "NULL", "~",     ".inf", "-.inf", ".nan", "y",     "n"};
  for (const char* special : kSpecial) {
    if (text == special) return true;
  }
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

}  // namespace ohprl

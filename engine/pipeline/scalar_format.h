// Scalars as text and back, strictly: the number formats the resolved pipeline writes are the
// ones the loader reads, so a value survives the round trip bit for bit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace ohprl {

/// Shortest text that parses back to the same double; always has a '.' or an exponent.
[[nodiscard]] std::string format_double(double value);
[[nodiscard]] std::optional<double> parse_double(const std::string& text);
[[nodiscard]] std::optional<std::int64_t> parse_int64(const std::string& text);
[[nodiscard]] std::optional<std::uint64_t> parse_uint64(const std::string& text);
[[nodiscard]] std::optional<bool> parse_bool(const std::string& text);
/// Whether a YAML reader would take this plain text for something other than a string.
[[nodiscard]] bool looks_like_non_string(const std::string& text);

}  // namespace ohprl

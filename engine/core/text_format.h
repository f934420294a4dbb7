// Quoting for the text formats ohprl writes (JSON summaries and traces, CSV tables).
#pragma once

#include <string>

namespace ohprl {

/// A JSON string literal, quotes included, with quotes, backslashes and control characters
/// escaped.
[[nodiscard]] std::string json_quote(const std::string& text);

/// A CSV field: as is when plain, else in double quotes with inner quotes doubled (RFC 4180).
[[nodiscard]] std::string csv_field(const std::string& text);

}  // namespace ohprl

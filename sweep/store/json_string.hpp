// A JSON string literal for the canonical parameter text that run ids hash
// (sweep/study/canonical_json.hpp), whose bytes must not change with a library's version; every
// other JSON output goes through nlohmann-json (sweep/store/json_dump.hpp).
#pragma once

#include <fmt/format.h>

#include <string>
#include <string_view>

namespace sandpile::store {

inline std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else
          out += c;  // UTF-8 passes through: JSON text is UTF-8
    }
  }
  return out + '"';
}

}  // namespace sandpile::store

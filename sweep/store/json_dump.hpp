// How sandpile writes JSON for other programs (query and status output, the run, merge and check
// summaries, the analysis reports and the analyses the store keeps): nlohmann-json objects that
// keep their keys in the order they were added, dumped by one function. It decides what the
// library's default would not: text that is not valid UTF-8 (a path, a column of a hand-made
// store) becomes U+FFFD rather than an exception halfway through the output. Non-finite numbers
// dump as null, numbers as the shortest text that reads back to the same double. The canonical
// parameter text that run ids hash is not written here (sweep/study/canonical_json.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace sandpile::store {

using Json = nlohmann::ordered_json;

// indent < 0: one line, no spaces; otherwise one member per line, indented by that many spaces.
inline std::string dump_json(const Json& value, int indent = -1) {
  return value.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace sandpile::store

// Canonical JSON of TOML values (see canonical_json.hpp for the rules).
#include "sweep/study/canonical_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace sandpile::sweep {

namespace {

// Integers up to 2^53 are exactly doubles, so printing them as doubles loses nothing and lets
// an integer 4 and a float 4.0 agree.
constexpr std::int64_t exact_double_limit = std::int64_t{1} << 53;

void append(std::string& out, const toml::node& node);

void append_table(std::string& out, const toml::table& t) {
  // toml::table iterates in key order already; sort explicitly so the canonical form does not
  // rest on a library detail.
  std::map<std::string, const toml::node*> sorted;
  for (const auto& [k, v] : t) sorted.emplace(std::string(k.str()), &v);
  out += '{';
  bool first = true;
  for (const auto& [k, v] : sorted) {
    if (!first) out += ',';
    first = false;
    out += json_string(k);
    out += ':';
    append(out, *v);
  }
  out += '}';
}

void append(std::string& out, const toml::node& node) {
  if (const auto* t = node.as_table()) return append_table(out, *t);
  if (const auto* a = node.as_array()) {
    out += '[';
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (i) out += ',';
      append(out, (*a)[i]);
    }
    out += ']';
    return;
  }
  if (auto i = node.value_exact<std::int64_t>()) {
    out += json_integer(*i);
  } else if (auto f = node.value_exact<double>()) {
    out += json_number(*f);
  } else if (auto s = node.value_exact<std::string>()) {
    out += json_string(*s);
  } else if (auto b = node.value_exact<bool>()) {
    out += *b ? "true" : "false";
  } else {
    // Dates and times: no scene key takes one, but the canonical form must still be total.
    std::ostringstream text;
    node.visit([&](const auto& n) { text << n; });
    out += json_string(text.str());
  }
}

}  // namespace

std::string json_number(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("JSON has no NaN or infinity");
  if (x == 0) return "0";  // also -0
  return fmt::format("{}", x);
}

std::string json_integer(std::int64_t i) {
  if (i >= -exact_double_limit && i <= exact_double_limit)
    return json_number(static_cast<double>(i));
  return fmt::format("{}", i);
}

std::string canonical_json(const toml::node& node) {
  std::string out;
  append(out, node);
  return out;
}

std::string display_value(const toml::node& node) {
  if (auto s = node.value_exact<std::string>()) return *s;
  return canonical_json(node);
}

}  // namespace sandpile::sweep

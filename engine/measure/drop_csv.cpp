#include "engine/measure/drop_csv.hpp"

#include <fmt/format.h>

namespace sandpile {

void write_drop_csv_header(std::FILE* out) {
  for (std::size_t k = 0; k < drop_columns.size(); ++k)
    fmt::print(out, "{}{}", k ? "," : "", drop_columns[k].name);
  fmt::print(out, "\n");
}

void write_drop_csv_row(std::FILE* out, const DropRecord& r) {
  for (std::size_t k = 0; k < drop_columns.size(); ++k) {
    if (k) std::fputc(',', out);
    std::visit([&](auto member) { fmt::print(out, "{}", r.*member); }, drop_columns[k].member);
  }
  std::fputc('\n', out);
}

}  // namespace sandpile

// Read-only SQL and its three output formats.
#include "sweep/store/query.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iterator>
#include <ostream>
#include <utility>

#include "sweep/store/sqlite_db.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::store {

namespace {

constexpr std::size_t table_cell_limit = 80;

Statement prepare_read_only(SqliteDb& db, std::string_view sql) {
  Statement statement = db.prepare(sql);
  if (!statement.read_only()) {
    throw_store_error(db.path(), fmt::format("refused \"{}\": the statement is not read-only; "
                                             "query only reads (the connection is read-only)",
                                             sql));
  }
  return statement;
}

std::vector<std::string> column_names(const Statement& statement) {
  std::vector<std::string> names;
  for (int i = 0; i < statement.column_count(); ++i) names.push_back(statement.column_name(i));
  return names;
}

Value column_value(const Statement& statement, int column) {
  switch (statement.column_type(column)) {
    case ColumnType::integer:
      return statement.column_int(column);
    case ColumnType::real:
      return statement.column_double(column);
    case ColumnType::text:
      return statement.column_text(column);
    case ColumnType::blob:
      return statement.column_blob(column);
    case ColumnType::null:
      break;
  }
  return std::monostate{};
}

std::vector<Value> row_values(const Statement& statement) {
  std::vector<Value> row;
  for (int i = 0; i < statement.column_count(); ++i) row.push_back(column_value(statement, i));
  return row;
}

std::string hex(const std::vector<std::byte>& bytes) {
  std::string text;
  text.reserve(2 * bytes.size());
  for (const std::byte b : bytes) fmt::format_to(std::back_inserter(text), "{:02x}", unsigned(b));
  return text;
}

std::string csv_field(const Value& value) {
  struct Visitor {
    std::string operator()(std::monostate) const { return {}; }
    std::string operator()(std::int64_t v) const { return fmt::format("{}", v); }
    std::string operator()(double v) const { return fmt::format("{}", v); }
    std::string operator()(const std::vector<std::byte>& v) const { return hex(v); }
    std::string operator()(const std::string& v) const {
      if (v.find_first_of(",\"\n") == std::string::npos) return v;
      std::string quoted = "\"";
      for (const char c : v) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
      return quoted + "\"";
    }
  };
  return std::visit(Visitor{}, value);
}

Json json_value(const Value& value) {
  struct Visitor {
    Json operator()(std::monostate) const { return nullptr; }
    Json operator()(std::int64_t v) const { return v; }
    Json operator()(double v) const { return v; }  // NaN and infinities dump as null
    Json operator()(const std::vector<std::byte>& v) const { return hex(v); }
    Json operator()(const std::string& v) const { return v; }
  };
  return std::visit(Visitor{}, value);
}

// A repeated column name keeps its first place and its last value, as a JSON reader that meets
// the key twice would.
Json json_row(const std::vector<std::string>& columns, const std::vector<Value>& values) {
  Json row = Json::object();
  for (std::size_t i = 0; i < values.size(); ++i) row[columns[i]] = json_value(values[i]);
  return row;
}

std::string table_cell(const Value& value) {
  struct Visitor {
    std::string operator()(std::monostate) const { return "NULL"; }
    std::string operator()(std::int64_t v) const { return fmt::format("{}", v); }
    std::string operator()(double v) const { return fmt::format("{:.10g}", v); }
    std::string operator()(const std::vector<std::byte>& v) const {
      return fmt::format("<blob {} bytes>", v.size());
    }
    std::string operator()(const std::string& v) const {
      std::string flat;
      for (const char c : v) flat += c == '\n' ? std::string("\\n") : std::string(1, c);
      if (flat.size() > table_cell_limit) flat = flat.substr(0, table_cell_limit - 3) + "...";
      return flat;
    }
  };
  return std::visit(Visitor{}, value);
}

// Display width in code points, which is also how fmt pads UTF-8 (σ, μ in study names).
std::size_t display_width(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0u) != 0x80u;
  }));
}

bool is_number(const Value& value) {
  return std::holds_alternative<std::int64_t>(value) || std::holds_alternative<double>(value);
}

// Streams rows to CSV or JSON; the two formats that need no column widths.
class RowWriter {
 public:
  RowWriter(OutputFormat format, std::vector<std::string> columns, std::ostream& out)
      : format_(format), columns_(std::move(columns)), out_(out) {
    if (format_ == OutputFormat::csv) {
      std::vector<std::string> header;
      for (const std::string& name : columns_) header.push_back(csv_field(name));
      print("{}\n", fmt::join(header, ","));
    } else {
      print("[");
    }
  }
  void row(const std::vector<Value>& values) {
    if (format_ == OutputFormat::csv) {
      std::vector<std::string> fields;
      for (const Value& value : values) fields.push_back(csv_field(value));
      print("{}\n", fmt::join(fields, ","));
      return;
    }
    // One row per line, so that a large result streams and line tools still see rows.
    print("{}\n  {}", rows_++ == 0 ? "" : ",", dump_json(json_row(columns_, values)));
  }
  void finish() {
    if (format_ == OutputFormat::json) print("{}]\n", rows_ == 0 ? "" : "\n");
  }

 private:
  template <typename... Args>
  void print(fmt::format_string<Args...> format, Args&&... args) {
    fmt::format_to(std::ostreambuf_iterator<char>(out_), format, std::forward<Args>(args)...);
  }
  OutputFormat format_;
  std::vector<std::string> columns_;
  std::ostream& out_;
  std::size_t rows_ = 0;
};

void write_table(const QueryResult& result, std::ostream& out) {
  const std::size_t n = result.columns.size();
  std::vector<std::vector<std::string>> cells;
  std::vector<std::size_t> widths(n);
  for (std::size_t c = 0; c < n; ++c) widths[c] = display_width(result.columns[c]);
  for (const auto& row : result.rows) {
    auto& text = cells.emplace_back();
    for (std::size_t c = 0; c < n; ++c) {
      text.push_back(table_cell(row[c]));
      widths[c] = std::max(widths[c], display_width(text.back()));
    }
  }
  auto iterator = std::ostreambuf_iterator<char>(out);
  for (std::size_t c = 0; c < n; ++c) {
    fmt::format_to(iterator, "{}{:<{}}", c == 0 ? "" : "  ", result.columns[c],
                   c + 1 == n ? 0 : widths[c]);
  }
  fmt::format_to(iterator, "\n");
  for (std::size_t c = 0; c < n; ++c) {
    fmt::format_to(iterator, "{}{:-<{}}", c == 0 ? "" : "  ", "", widths[c]);
  }
  fmt::format_to(iterator, "\n");
  for (std::size_t r = 0; r < cells.size(); ++r) {
    for (std::size_t c = 0; c < n; ++c) {
      // Numbers right-aligned so digits line up; text left-aligned.
      const char* gap = c == 0 ? "" : "  ";
      if (is_number(result.rows[r][c])) {
        fmt::format_to(iterator, "{}{:>{}}", gap, cells[r][c], widths[c]);
      } else if (c + 1 == n) {
        fmt::format_to(iterator, "{}{}", gap, cells[r][c]);  // no trailing blanks
      } else {
        fmt::format_to(iterator, "{}{:<{}}", gap, cells[r][c], widths[c]);
      }
    }
    fmt::format_to(iterator, "\n");
  }
  fmt::format_to(iterator, "({} row{})\n", cells.size(), cells.size() == 1 ? "" : "s");
}

}  // namespace

std::optional<OutputFormat> parse_output_format(std::string_view name) {
  if (name == "table") return OutputFormat::table;
  if (name == "csv") return OutputFormat::csv;
  if (name == "json") return OutputFormat::json;
  return std::nullopt;
}

QueryResult run_query(SqliteDb& db, std::string_view sql) {
  Statement statement = prepare_read_only(db, sql);
  QueryResult result{column_names(statement), {}};
  while (statement.step()) result.rows.push_back(row_values(statement));
  return result;
}

Json json_rows(const QueryResult& result) {
  Json rows = Json::array();
  for (const auto& row : result.rows) rows.push_back(json_row(result.columns, row));
  return rows;
}

void write_result(const QueryResult& result, OutputFormat format, std::ostream& out) {
  if (format == OutputFormat::table) {
    write_table(result, out);
    return;
  }
  RowWriter writer(format, result.columns, out);
  for (const auto& row : result.rows) writer.row(row);
  writer.finish();
}

void write_query(SqliteDb& db, std::string_view sql, OutputFormat format, std::ostream& out) {
  if (format == OutputFormat::table) {
    write_table(run_query(db, sql), out);
    return;
  }
  Statement statement = prepare_read_only(db, sql);
  RowWriter writer(format, column_names(statement), out);
  while (statement.step()) writer.row(row_values(statement));
  writer.finish();
}

void export_table(SqliteDb& db, std::string_view table_or_view, std::ostream& out) {
  Statement known =
      db.prepare("SELECT 1 FROM sqlite_master WHERE type IN ('table', 'view') AND name = ?1");
  known.bind_all(table_or_view);
  if (!known.step()) {
    throw_store_error(db.path(), fmt::format("has no table or view named \"{}\"", table_or_view));
  }
  std::string quoted;
  for (const char c : table_or_view) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  write_query(db, fmt::format("SELECT * FROM \"{}\"", quoted), OutputFormat::csv, out);
}

}  // namespace sandpile::store

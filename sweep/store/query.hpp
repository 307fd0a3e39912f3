// `sandpile query` and `sandpile export`: arbitrary read-only SQL over a store, printed as an
// aligned table for people or as CSV/JSON for other tools.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sweep/store/json_dump.hpp"

namespace sandpile::store {

class SqliteDb;

enum class OutputFormat { table, csv, json };
// "table", "csv" or "json".
std::optional<OutputFormat> parse_output_format(std::string_view name);

using Value =
    std::variant<std::monostate, std::int64_t, double, std::string, std::vector<std::byte>>;

struct QueryResult {
  std::vector<std::string> columns;
  std::vector<std::vector<Value>> rows;
};

// Runs one statement. A statement that would write is refused before it runs (StoreError
// "... is not read-only"); the read-only connection of open_store_read_only is the second
// guard, for whatever sqlite3_stmt_readonly lets through.
QueryResult run_query(SqliteDb& db, std::string_view sql);

// Table: aligned columns, NULL shown as NULL, long text cut at 80 characters, blobs by size.
// CSV (RFC 4180 quoting, "\n" line ends): a header row, NULL as an empty field, blobs as hex.
// JSON: an array of objects, NULL and non-finite numbers as null, blobs as hex strings.
// Numbers in CSV and JSON are the shortest text that reads back to the same double.
void write_result(const QueryResult& result, OutputFormat format, std::ostream& out);

// The rows as write_result's JSON has them, for a document that holds them among other members.
Json json_rows(const QueryResult& result);

// run_query + write_result; CSV and JSON are streamed row by row, so a large table never sits
// in memory.
void write_query(SqliteDb& db, std::string_view sql, OutputFormat format, std::ostream& out);

// A table or view of the store, as CSV. Refuses names that are neither.
void export_table(SqliteDb& db, std::string_view table_or_view, std::ostream& out);

}  // namespace sandpile::store

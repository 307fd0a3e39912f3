// No output may be an input: a command refuses to write over one of the files it reads, or
// over any SQLite file (a result store, or its -wal, -shm or -journal), unless the user says
// --force. `export q.sqlite drops -o q.sqlite` once left a store as a 2 KB CSV and exited 0.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sandpile::cli {

// True when path names an existing file that starts with SQLite's header, or the side file of
// one ("-wal", "-shm", "-journal" beside a database).
bool is_sqlite_file(const std::filesystem::path& path);

// Throws std::runtime_error (exit 1) naming the option, the path and what it is, unless force:
// when `output` is, after links are resolved, the same file as one of `inputs` (hard links
// too), or an SQLite file. "" and "-" (standard output) pass.
void refuse_output_over_inputs(const std::string& output, std::string_view option,
                               const std::vector<std::string>& inputs, bool force);

}  // namespace sandpile::cli

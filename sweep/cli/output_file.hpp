// An output file that replaces its target only when it is complete: it is written under a
// hidden temporary name in the target's folder and renamed over the target by commit(), so an
// existing file is never truncated first, and a failed or interrupted write (full disk, an
// error of the command, SIGINT/SIGTERM/SIGHUP) leaves the target as it was and nothing beside it.
// A target that is a symbolic link is replaced where the link points; the link stays.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

namespace sandpile::cli {

class OutputFile {
 public:
  enum class Kind {
    stream,   // opened here: file() and stream() write to it, errors are checked at commit()
    by_path,  // written by a function that takes a path (pictures, VTK): write_path() is given
  };
  // "" and "-" stand for standard output (stream kind only); finish_command checks it again at
  // exit. Throws std::runtime_error naming `path` and the system's reason.
  explicit OutputFile(const std::string& path, Kind kind = Kind::stream);
  ~OutputFile();  // removes the temporary file unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* file() const { return file_; }
  std::ostream& stream();
  // The temporary file (the same extension as the target, for writers that choose the format
  // by it); standard output has none.
  const std::filesystem::path& write_path() const { return temp_; }
  const std::string& path() const { return path_; }
  bool is_standard_output() const { return standard_output_; }

  // Checks every write, closes, and renames over the target; throws std::runtime_error
  // "cannot write '<path>': <reason>" (the temporary file is removed). Standard output: flush().
  void commit();
  // Flushes and checks what was written so far (a reader of standard output sees each record as
  // it is made, and a broken one stops the command at once); throws as commit() does, for
  // standard output "cannot write standard output: <reason>".
  void flush();
  // "standard output" or "'path'", for messages.
  std::string display_name() const;

 private:
  [[noreturn]] void fail(const std::string& reason);

  std::string path_;
  std::filesystem::path target_, temp_;
  std::FILE* file_ = nullptr;
  struct Buffer;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
  int registration_ = -1;
  bool standard_output_ = false;
};

// The text of a writer's error with the temporary name replaced by the target's.
std::string with_target_name(std::string message, const OutputFile& output);

}  // namespace sandpile::cli

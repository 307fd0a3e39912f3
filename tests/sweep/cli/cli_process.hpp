// The `sandpile` executable run as a user runs it: in a fresh directory, with stdout and stderr
// kept apart (JSON and CSV go to stdout, messages to stderr) and the exit status.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sandpile::cli::testing {

struct Ran {
  int status = -1;  // exit status; -1 when it did not exit normally
  std::string out, err;
};

// A directory of its own per test, under GoogleTest's temp dir.
inline std::filesystem::path test_dir() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(::testing::TempDir()) / "sandpile_cli" /
                   test->test_suite_name() / test->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Runs shell text in dir, stdout and stderr to files there.
inline Ran run_shell(const std::filesystem::path& dir, const std::string& command) {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string line = "cd '" + dir.string() + "' && " + command + " > '" + out.string() +
                           "' 2> '" + err.string() + "' < /dev/null";
  const int raw = std::system(line.c_str());
  Ran r;
  r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

// Runs `env sandpile args` in dir; args and env are shell text (quote what needs it).
inline Ran run_in(const std::filesystem::path& dir, const std::string& args,
                  const std::string& env = "") {
  return run_shell(dir, env + " '" + SANDPILE_BINARY + "' " + args);
}

inline bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline std::string source_file(const std::string& relative) {
  return std::string(SANDPILE_SOURCE_DIR) + "/" + relative;
}

// A study of `seeds` runs of 2 composite grains, each drop capped at 50 ms: well under a second.
inline std::string tiny_study(const std::string& name, int seeds = 1) {
  return "[study]\nname = \"" + name +
         "\"\n[scene]\nmodel = \"composite\"\n"
         "effects = [\"gravity\", \"contact\", \"springs\", \"platform\"]\n"
         "[grain]\nL = 3e-3\nL_over_r = 4\n[drop]\ngrains = 2\nheight = 2e-3\nmax_time = 0.05\n"
         "[sweep]\nseeds = { count = " +
         std::to_string(seeds) + ", base = 1 }\n";
}

}  // namespace sandpile::cli::testing

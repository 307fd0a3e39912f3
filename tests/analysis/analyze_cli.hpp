// `sandpile analyze ...` in-process, for the tests of both analysis targets: registers the
// command with the given registrar on a fresh CLI::App, parses the arguments and returns what it
// printed to its out and err streams, and whether parsing threw.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "analysis/cli/analyze_command.hpp"

namespace sandpile::analysis::testing {

struct Outcome {
  std::string out, err;
  bool threw = false;
};

inline std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  return text;
}

// register_analyze: register_analyze_command or db::register_analyze_with_database.
inline Outcome run_analyze(void (*register_analyze)(CLI::App&, AnalyzeIo),
                           std::vector<std::string> args) {
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  CLI::App app("sandpile");
  register_analyze(app, {out, err});
  args.insert(args.begin(), {"sandpile", "analyze"});
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  Outcome r;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::Error&) {
    r.threw = true;
  }
  r.out = read_all(out), r.err = read_all(err);
  std::fclose(out), std::fclose(err);
  return r;
}

}  // namespace sandpile::analysis::testing

#pragma once

#include <CLI/CLI.hpp>

#include <optional>

namespace gaitdds::tools {

// Exit code of every gaitdds program for a mistake in what it was given
// (a mistyped option, a bad value, a file that cannot be used).
inline constexpr int kExitBadInput = 2;

// Parses the command line. Returns the exit code when the program should
// stop now: 0 after --help (printed), kExitBadInput after a mistake (CLI11's
// one-line message on stderr, which names the option); nothing when it
// should go on. CLI11's own codes (105, 109, ...) are not what the docs
// promise, so no tool uses CLI11_PARSE.
[[nodiscard]] inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitBadInput;
  }
  return std::nullopt;
}

}  // namespace gaitdds::tools

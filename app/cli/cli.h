// cli.h — the command-line conventions every shadelab executable follows.
//
//   exit 0  success (and --help, --version)
//   exit 1  a runtime failure: an unreadable preset, a failed render, a file that could not be written
//   exit 2  a usage error: every error CLI11 raises (unknown option, missing or malformed value), and
//           the checks a program makes on its own arguments
//
// Messages go to standard error as "<program>: <what is wrong>", naming the path and the reason.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace shadelab::cli {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// "<program> <VERSION> (<git describe>)".
std::string versionText(std::string_view program);

// Adds --version and an epilog listing the exit codes to `app` (call before adding subcommands, so
// they inherit the epilog's neighbours; the epilog is the top-level app's).
void addConventions(CLI::App& app, std::string_view program);

// Parses argv. Returns nullopt when the program should go on; otherwise the exit code to return at
// once: 0 after printing --help or --version, kExitUsage after printing a CLI11 error with a hint to
// run --help.
std::optional<int> parse(CLI::App& app, int argc, char** argv);

}  // namespace shadelab::cli

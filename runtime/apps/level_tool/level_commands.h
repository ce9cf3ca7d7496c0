#pragma once
// tarn-level's subcommands, one row each in a table (level_commands.cpp): its name, a line for
// --help, and its main, which parses its own options (declared through apps/common) and
// returns the exit code. A new subcommand is a run function and a row; `tarn-level SUB --help`
// lists its options. GL-free, so the subcommands build and are tested with the pure libraries.
//
//   tarn-level info LEVEL                             a JSON summary on stdout
//   tarn-level validate LEVEL                         exit 0, or the one error: line
//   tarn-level set LEVEL --surface ID KEY=VALUE...    surface settings, saved atomically
//   tarn-level export LEVEL OUT.glb|OUT.gltf [--terrain-error M] [--buffers embedded|separate]

#include <span>
#include <string>
#include <vector>

namespace tarn::level_tool {

// Runs with the arguments after the subcommand's name; returns the exit code (0 done, 1 refused
// with one `error:` line on stderr).
using SubcommandMain = int (*)(std::span<const std::string> args);

struct LevelSubcommand {
  const char* name;     // `tarn-level <name> ...`
  const char* summary;  // one line for --help
  SubcommandMain run;
};

std::span<const LevelSubcommand> level_subcommands();

// The whole tool: argv[1..].
int run_level_tool(const std::vector<std::string>& args);

}  // namespace tarn::level_tool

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

#include "common/subcommands.h"

namespace tarn::level_tool {

std::span<const apps::Subcommand> level_subcommands();

// The whole tool: argv[1..].
int run_level_tool(const std::vector<std::string>& args);

}  // namespace tarn::level_tool

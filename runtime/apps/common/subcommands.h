#pragma once
// A tool made of subcommands (`tarn-level info ...`, `tarn-bench paint ...`): one table of
// rows, each a name, a line for --help and the subcommand's main, which parses its own options.
// From the table come the tool's --help list and the dispatch, with the project's one-line
// refusals of a missing or unknown name.

#include <span>
#include <string>
#include <vector>

namespace tarn::apps {

// Runs with the arguments after the subcommand's name; returns the exit code (0 done, 1
// refused with one `error:` line on stderr).
using SubcommandMain = int (*)(std::span<const std::string> args);

struct Subcommand {
  const char* name;     // `tool <name> ...`
  const char* summary;  // one line for --help
  SubcommandMain run;
};

// What the table's rows are called, in --help and in the refusals.
struct SubcommandNoun {
  const char* placeholder;  // in the usage line and a missing name's refusal: "SUBCOMMAND"
  const char* singular;     // "subcommand": "unknown subcommand (see --help)"
  const char* heading;      // the --help list's first line: "subcommands (...):"
};

// The tool: `usage` and `about` for --help, which lists the table under noun.heading;
// args are argv[1..]. The first word names the row to run with the rest.
int run_subcommand_tool(const char* usage, const char* about, const SubcommandNoun& noun,
                        std::span<const Subcommand> table, const std::vector<std::string>& args);

}  // namespace tarn::apps

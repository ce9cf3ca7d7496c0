#pragma once
// The tools' shared command-line front-end, over CLI11. A tool describes its interface once
// (a ToolInterface: usage line, blurb, and a function declaring every option bound to a field
// of its options struct); from that one declaration come the parsing, the range checks, the
// refusals, --help and --version. run_tool() wraps a tool's main: --help and --version go to
// stdout with exit code 0,
// and a parse failure, a returned Error or a thrown exception becomes the project's one line
// `error: <place>: <reason>` on stderr with exit code 1.
//
// No GL and no UI here, so the option parsers link into the unit tests. CLI11 itself is only
// included by the .cpp files that declare options.

#include <cstdio>
#include <exception>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"

namespace CLI {
class App;
}

namespace tarn::apps {

// Prints `error: <message>` as one line on stderr (line breaks inside become "; ") and returns
// the exit code 1, so a failing step can `return report(error);`.
int report(const Error& error);

// The allowed values of a number option, named once and used by its parsing, its refusal and
// its --help line. Bounds are inclusive unless marked open; an absent bound is infinite.
struct NumberRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  bool contains(double value) const;
  // "in (0, 1]", "at least 1", "above 0", or "a finite number" when unbounded.
  std::string text() const;
};

// The one range of every tool's --dt (viewer, schedule, sim, bench), in seconds: a frame or step
// longer than a second is never meant (a typo of milliseconds, say), and above 0 or nothing moves.
inline constexpr NumberRange kTimeStepRangeS{0.0, 1.0, true, false};

// Which options the command line named (by their long name, "--size"), for rules between options.
using OptionGiven = std::function<bool(const std::string& name)>;

// One tool's command line, described once.
template <typename Options>
struct ToolInterface {
  const char* usage;  // after "usage: ", e.g. "tarn-viewer LEVEL [options]"
  const char* about;  // printed under the usage line by --help; may be empty
  // Declares every option on `app`, each bound to a field of `options`.
  void (*declare)(CLI::App& app, Options& options);
  // Rules between options that no single declaration says (a required option, a pair that
  // only works together); runs after a parse without --help. May be null.
  Status (*check)(const Options& options, const OptionGiven& given) = nullptr;
  // --help text after the options (where files go, the list of suites); may be null.
  const char* footer = nullptr;
  // When set, the first argument that is not an option and everything after it is left
  // unparsed in this field (tarn-bench's suite and its options).
  std::vector<std::string> Options::*rest = nullptr;
};

// A parsed command line: the options, or that --help (then print help_text()) or --version
// (then print version_text()) was asked for.
template <typename Options>
struct CommandLine {
  Options options;
  bool help = false;
  bool version = false;
};

// What every tool's --version prints: "<tool> (tarn) <version>\n", the tool being the first word
// of its usage line and the version the project's one number (core/version.h, from CMake).
std::string version_text(const char* usage);

namespace detail {
struct ToolText {
  const char* usage;
  const char* about;
  const char* footer;
};
struct Parsed {
  bool help = false;
  bool version = false;
  std::vector<std::string> rest;
  OptionGiven given;  // valid while the parse's App lives: only inside parse_args
};
// Builds the App, lets `declare` add the options, parses `args`; `after` runs on success while
// the App still lives. Errors come back as Error{"", option, reason}.
Status parse_args(const ToolText& text, bool keeps_rest,
                  const std::function<void(CLI::App&)>& declare,
                  const std::vector<std::string>& args,
                  const std::function<Status(const Parsed&)>& after);
std::string help_text(const ToolText& text, const std::function<void(CLI::App&)>& declare);
}  // namespace detail

template <typename Options>
Result<CommandLine<Options>> parse_command_line(const ToolInterface<Options>& tool,
                                                const std::vector<std::string>& args) {
  CommandLine<Options> line;
  Status parsed = detail::parse_args(
      {tool.usage, tool.about, tool.footer}, tool.rest != nullptr,
      [&](CLI::App& app) { tool.declare(app, line.options); }, args,
      [&](const detail::Parsed& outcome) -> Status {
        line.help = outcome.help;
        line.version = outcome.version;
        if (tool.rest) line.options.*tool.rest = outcome.rest;
        if (line.help || line.version || !tool.check) return Ok{};
        return tool.check(line.options, outcome.given);
      });
  if (!parsed) return parsed.error();
  return line;
}

template <typename Options>
std::string help_text(const ToolInterface<Options>& tool) {
  Options defaults;
  return detail::help_text({tool.usage, tool.about, tool.footer},
                           [&](CLI::App& app) { tool.declare(app, defaults); });
}

// A tool's main: parses `args` (argv[1..]) and calls `run(options)`, which returns the exit code
// (int) or a Status. Prints --help and --version, and turns every failure into one `error:`
// line, exit code 1.
template <typename Options, typename Run>
int run_tool(const ToolInterface<Options>& tool, const std::vector<std::string>& args, Run run) {
  try {
    auto line = parse_command_line(tool, args);
    if (!line) return report(line.error());
    if (line->help) {
      std::fputs(help_text(tool).c_str(), stdout);
      return 0;
    }
    if (line->version) {
      std::fputs(version_text(tool.usage).c_str(), stdout);
      return 0;
    }
    if constexpr (std::is_same_v<std::invoke_result_t<Run, const Options&>, Status>) {
      const Status status = run(line->options);
      return status ? 0 : report(status.error());
    } else {
      return run(line->options);
    }
  } catch (const std::exception& thrown) {
    return report(Error{"", "", thrown.what()});
  }
}

template <typename Options, typename Run>
int run_tool(const ToolInterface<Options>& tool, int argc, char** argv, Run run) {
  return run_tool(tool, std::vector<std::string>(argv + 1, argv + argc), run);
}

// --- Declaring options: each takes its long name ("--size"), the placeholder --help shows for
// its value ("WxH"), and its --help text. A value option given twice is refused unless declared
// repeatable; an option without its value is refused with "needs a value".

enum class Repeats { kNo, kYes };

// The general form: `take(text)` parses and stores one value and returns "" or the reason it
// is refused.
void add_value(CLI::App& app, const std::string& name, const std::string& placeholder,
               const std::string& help, std::function<std::string(const std::string&)> take,
               Repeats repeats = Repeats::kNo);

void add_flag(CLI::App& app, const std::string& name, bool& target, const std::string& help);

// The tool's one positional argument (LEVEL); a second is refused as "only one LEVEL".
void add_positional(CLI::App& app, const std::string& name, std::string& target,
                    const std::string& help);

// A number in `range`, refused as "needs <what>, <range>" (whole numbers only for int). The
// --help line ends with the range.
// Target: int, float, double, or std::optional of one of them (instantiated in the .cpp).
template <typename Target>
void add_number(CLI::App& app, const std::string& name, const std::string& placeholder,
                Target& target, const NumberRange& range, const std::string& what,
                const std::string& help);

// A non-empty text (a path, a name); `refusal` is the reason for an empty one, or for one that
// lacks `suffix` when a suffix is given (".png").
void add_text(CLI::App& app, const std::string& name, const std::string& placeholder,
              std::string& target, const std::string& refusal, const std::string& help,
              const std::string& suffix = "");
void add_text(CLI::App& app, const std::string& name, const std::string& placeholder,
              std::optional<std::string>& target, const std::string& refusal,
              const std::string& help, const std::string& suffix = "");

// One of `names`; `take` gets its index. Refused as "must be a, b or c".
void add_choice(CLI::App& app, const std::string& name, const std::string& placeholder,
                const std::vector<std::string>& names, std::function<void(size_t index)> take,
                const std::string& help);

// --size WxH: a frame or window size, each side in [16, 8192] pixels (core/parse_number.h).
void add_size_option(CLI::App& app, int& width, int& height, const std::string& help);

// "a, b or c".
std::string one_of(const std::vector<std::string>& names);

}  // namespace tarn::apps

#include "common/subcommands.h"

#include <algorithm>

#include "common/command_line.h"
#include "level/level_schema.h"

namespace tarn::apps {
namespace {

// The subcommand and its own arguments, which the subcommand parses.
struct SubcommandWords {
  std::vector<std::string> name_and_args;
};

std::string subcommand_list(const SubcommandNoun& noun, std::span<const Subcommand> table) {
  size_t width = 0;
  for (const Subcommand& sub : table)
    width = std::max(width, std::string(sub.name).size());
  std::string list = std::string("\n") + noun.heading + "\n";
  for (const Subcommand& sub : table) {
    std::string name = sub.name;
    name.resize(width + 1, ' ');
    list += "  " + name + " " + sub.summary + "\n";
  }
  return list;
}

}  // namespace

int run_subcommand_tool(const char* usage, const char* about, const SubcommandNoun& noun,
                        std::span<const Subcommand> table, const std::vector<std::string>& args) {
  const std::string footer = subcommand_list(noun, table);
  const ToolInterface<SubcommandWords> command_line{
      .usage = usage,
      .about = about,
      .declare = [](CLI::App&, SubcommandWords&) {},
      .check = nullptr,
      .footer = footer.c_str(),
      .rest = &SubcommandWords::name_and_args,
  };
  return run_tool(command_line, args, [&](const SubcommandWords& command) {
    const std::vector<std::string>& words = command.name_and_args;
    if (words.empty()) {
      return report({"", noun.placeholder,
                     std::string("missing: name a ") + noun.singular + " (see --help)"});
    }
    for (const Subcommand& sub : table) {
      if (words.front() == sub.name) return sub.run(std::span<const std::string>(words).subspan(1));
    }
    return report({"", schema::printable(words.front()),
                   std::string("unknown ") + noun.singular + " (see --help)"});
  });
}

}  // namespace tarn::apps

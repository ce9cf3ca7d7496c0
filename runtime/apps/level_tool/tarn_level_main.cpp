// tarn-level: a level from the command line, for pipelines and scripts (level_commands.h).
#include "level_tool/level_commands.h"

int main(int argc, char** argv) {
  return tarn::level_tool::run_level_tool(std::vector<std::string>(argv + 1, argv + argc));
}

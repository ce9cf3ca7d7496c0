// The README's table of editor shortcuts is the command table (kEditorCommands): every command
// with keys or a mouse gesture, in the table's order, with the same input and the same words,
// so neither can gain, lose or reword a shortcut alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "ui/commands.h"

namespace tarn::editor {
namespace {

using Row = std::pair<std::string, std::string>;  // input, action

// Case and backticks are the README's markup, not its content.
std::string normalised(std::string_view cell) {
  std::string text(cell);
  text.erase(std::remove(text.begin(), text.end(), '`'), text.end());
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const size_t first = text.find_first_not_of(' '), last = text.find_last_not_of(' ');
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

// The rows of the table under "| input | action |" in the README's editor section.
std::vector<Row> readme_shortcut_rows() {
  std::ifstream readme(std::string(TARN_SOURCE_DIR) + "/README.md");
  std::string line;
  std::vector<Row> rows;
  bool in_table = false;
  while (std::getline(readme, line)) {
    if (line == "| input | action |") {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    if (line.rfind("| ---", 0) == 0) continue;
    if (line.empty() || line[0] != '|') break;
    const size_t middle = line.find('|', 1);
    const size_t end = line.find('|', middle + 1);
    rows.emplace_back(normalised(line.substr(1, middle - 1)),
                      normalised(line.substr(middle + 1, end - middle - 1)));
  }
  return rows;
}

TEST(EditorShortcuts, TheReadmeListsExactlyTheCommandTablesInputsInOrder) {
  const std::vector<Row> readme = readme_shortcut_rows();
  std::vector<Row> table;
  for (const Command& command : editor_commands()) {
    if (input_text(command).empty()) continue;  // menu only: not a shortcut
    table.emplace_back(normalised(input_text(command)), normalised(command.help));
  }
  ASSERT_FALSE(readme.empty()) << "no '| input | action |' table in README.md";
  EXPECT_EQ(readme, table);
}

}  // namespace
}  // namespace tarn::editor

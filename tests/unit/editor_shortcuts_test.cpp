// The README's table of editor shortcuts is a copy of the Help window's (editor_shortcuts()):
// the same keys, in the same order, so neither can gain or lose a shortcut alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ui/shortcuts.h"

namespace tarn::editor {
namespace {

std::string normalised(std::string text) {
  text.erase(std::remove(text.begin(), text.end(), '`'), text.end());
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const size_t first = text.find_first_not_of(' '), last = text.find_last_not_of(' ');
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

// The first cells of the table under "| input | action |" in the README's editor section.
std::vector<std::string> readme_shortcut_keys() {
  std::ifstream readme(std::string(TARN_SOURCE_DIR) + "/README.md");
  std::string line;
  std::vector<std::string> keys;
  bool in_table = false;
  while (std::getline(readme, line)) {
    if (line == "| input | action |") {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    if (line.rfind("| ---", 0) == 0) continue;
    if (line.empty() || line[0] != '|') break;
    const size_t end = line.find('|', 1);
    keys.push_back(normalised(line.substr(1, end - 1)));
  }
  return keys;
}

TEST(EditorShortcuts, TheReadmeListsTheHelpWindowsShortcutsInOrder) {
  const std::vector<std::string> readme = readme_shortcut_keys();
  std::vector<std::string> help;
  for (const Shortcut& shortcut : editor_shortcuts())
    help.push_back(normalised(shortcut.keys));
  ASSERT_FALSE(readme.empty()) << "no '| input | action |' table in README.md";
  EXPECT_EQ(readme, help);
}

}  // namespace
}  // namespace tarn::editor

#include "ui/commands.h"

namespace tarn::editor {

namespace {

// The table's rows are in CommandId order, so an id is its row's index.
constexpr bool rows_in_id_order() {
  for (size_t k = 0; k < kCommandCount; ++k)
    if (static_cast<size_t>(kEditorCommands[k].id) != k) return false;
  return true;
}
static_assert(rows_in_id_order(), "kEditorCommands must list every CommandId once, in order");

constexpr bool every_keys_text_parses() {
  for (const Command& command : kEditorCommands)
    if (!count_chords(command.keys)) return false;
  return true;
}
static_assert(every_keys_text_parses(), "a command's keys are not chords parse_chord reads");

}  // namespace

std::string chord_text(KeyChord chord) {
  std::string text;
  for (const auto& [name, bit] : chord_detail::kModifierNames) {
    if (chord.mods & bit) text += std::string(name) + "+";
  }
  const int k = chord.key;
  if ((k >= 'A' && k <= 'Z') || (k >= '0' && k <= '9') || k == '[' || k == ']') {
    text += static_cast<char>(k);
  } else if (k == key::kSpace) {
    text += "Space";
  } else if (k == key::kEscape) {
    text += "Esc";
  } else if (k >= key::kF1 && k < key::kF1 + 12) {
    text += "F" + std::to_string(k - key::kF1 + 1);
  } else {
    text += "?";
  }
  return text;
}

std::vector<KeyChord> parse_chords(std::string_view keys) {
  std::vector<KeyChord> chords;
  if (!count_chords(keys)) return chords;
  while (!keys.empty()) {
    const size_t comma = keys.find(", ");
    chords.push_back(*parse_chord(keys.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    keys.remove_prefix(comma + 2);
  }
  return chords;
}

const char* menu_name(Menu menu) {
  switch (menu) {
    case Menu::kNone:
      return "";
    case Menu::kFile:
      return "File";
    case Menu::kEdit:
      return "Edit";
    case Menu::kTools:
      return "Tools";
    case Menu::kView:
      return "View";
    case Menu::kSimulation:
      return "Simulation";
  }
  return "";
}

std::span<const Command> editor_commands() {
  return kEditorCommands;
}

const Command& command(CommandId id) {
  return kEditorCommands[static_cast<size_t>(id)];
}

std::string_view input_text(const Command& command) {
  return command.keys.empty() ? command.gesture : command.keys;
}

std::optional<CommandId> command_for_chord(KeyChord chord) {
  chord.mods &= kChordMods;
  for (const Command& command : kEditorCommands) {
    for (const KeyChord& bound : parse_chords(command.keys))
      if (bound == chord) return command.id;
  }
  return std::nullopt;
}

void CommandBindings::bind(CommandId id, CommandBinding binding) {
  bindings_[static_cast<size_t>(id)] = std::move(binding);
}

bool CommandBindings::enabled(CommandId id) const {
  const CommandBinding& binding = bindings_[static_cast<size_t>(id)];
  return binding.run && (!binding.enabled || binding.enabled());
}

std::optional<bool> CommandBindings::checked(CommandId id) const {
  const CommandBinding& binding = bindings_[static_cast<size_t>(id)];
  if (!binding.checked) return std::nullopt;
  return binding.checked();
}

std::string CommandBindings::label(CommandId id) const {
  const CommandBinding& binding = bindings_[static_cast<size_t>(id)];
  return binding.live_label ? binding.live_label() : std::string(command(id).label);
}

bool CommandBindings::run(CommandId id) const {
  if (!enabled(id)) return false;
  bindings_[static_cast<size_t>(id)].run();
  return true;
}

bool CommandBindings::press(KeyChord chord, bool repeat, bool typing) const {
  const std::optional<CommandId> id = command_for_chord(chord);
  if (!id) return false;
  const Command& found = command(*id);
  if (repeat && !found.repeats) return false;
  if (typing && !found.while_typing) return false;
  return run(*id);
}

}  // namespace tarn::editor

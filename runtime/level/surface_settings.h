#pragma once
// The settings of one water surface that tools may change by name (`tarn-level set LEVEL
// --surface ID fog.density=0.3`): each key is the field's path inside a surface in level.json
// (docs/level-format.md), with its unit and the schema's range. A value is parsed here; whether
// it is allowed is the schema's one rule (validate_surface), so a tool accepts exactly what the
// loader and the editor accept.

#include <span>
#include <string>
#include <string_view>

#include "core/error.h"
#include "level/level.h"
#include "level/level_schema.h"

namespace tarn::schema {

enum class SettingValue {
  kNumber,  // one number
  kColor,   // "r,g,b"
  kModel,   // "wave" or "columns"
  kText,    // any non-empty text
};

struct SurfaceSetting {
  const char* key;  // "fog.density"
  SettingValue value;
  const char* unit;    // "m", "per m", "m/s", "" (none)
  const Range* range;  // the schema's range (numbers and colour channels); null otherwise
  double* (*number)(WaterSurface&);  // the field of a kNumber key; null otherwise
};

// Every settable key, in level.json's order.
std::span<const SurfaceSetting> surface_settings();

// Parses `text` as the value of `key` and stores it in `surface`. Refused (Error{file, place,
// reason}, place "<place>.<key>") for an unknown key or a value that does not parse; the range
// is not checked here: validate the surface (or the level) after the change.
Status set_surface_setting(WaterSurface& surface, std::string_view key, const std::string& text,
                           const std::string& place, const std::string& file);

// One line per key for --help: "  fog.density     per m, [0, 10]".
std::string surface_settings_help();

}  // namespace tarn::schema

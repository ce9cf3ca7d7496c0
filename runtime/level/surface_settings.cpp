#include "level/surface_settings.h"

#include <array>

#include "core/parse_number.h"

namespace tarn::schema {

namespace {

constexpr std::array<SurfaceSetting, 10> kSurfaceSettings = {{
    {"name", SettingValue::kText, "", nullptr, nullptr},
    {"level_m", SettingValue::kNumber, "m", &kHeightRangeM,
     [](WaterSurface& s) { return &s.level_m; }},
    {"fog.color", SettingValue::kColor, "linear RGB", &kFogColorRange, nullptr},
    {"fog.density", SettingValue::kNumber, "per m", &kFogDensityRangePerM,
     [](WaterSurface& s) { return &s.fog.density; }},
    {"sim.model", SettingValue::kModel, "", nullptr, nullptr},
    {"sim.cell_m", SettingValue::kNumber, "m", &kCellSizeRangeM,
     [](WaterSurface& s) { return &s.sim.cell_m; }},
    {"sim.wave_speed", SettingValue::kNumber, "m/s", &kWaveSpeedRangeMPerS,
     [](WaterSurface& s) { return &s.sim.wave_speed; }},
    {"sim.damping", SettingValue::kNumber, "per step", &kDampingRange,
     [](WaterSurface& s) { return &s.sim.damping; }},
    {"reflection.scale", SettingValue::kNumber, "of the view", &kReflectionScaleRange,
     [](WaterSurface& s) { return &s.reflection.scale; }},
    {"reflection.importance", SettingValue::kNumber, "", &kImportanceRange,
     [](WaterSurface& s) { return &s.reflection.importance; }},
}};

}  // namespace

std::span<const SurfaceSetting> surface_settings() {
  return kSurfaceSettings;
}

Status set_surface_setting(WaterSurface& surface, std::string_view key, const std::string& text,
                           const std::string& place, const std::string& file) {
  // "water.surfaces[0].fog.density", each part of the key shown as field_place shows keys.
  std::string at = place;
  for (size_t start = 0; start <= key.size();) {
    const size_t dot = std::min(key.find('.', start), key.size());
    at = field_place(at, key.substr(start, dot - start));
    start = dot + 1;
  }
  const SurfaceSetting* setting = nullptr;
  for (const SurfaceSetting& s : kSurfaceSettings)
    if (key == s.key) setting = &s;
  if (!setting) return Error{file, at, "is not a surface setting (see --help)"};
  switch (setting->value) {
    case SettingValue::kText:
      if (text.empty()) return Error{file, at, "must not be empty"};
      surface.name = text;
      return Ok{};
    case SettingValue::kModel:
      if (text == to_string(SimModel::kWave)) {
        surface.sim.model = SimModel::kWave;
      } else if (text == to_string(SimModel::kColumns)) {
        surface.sim.model = SimModel::kColumns;
      } else {
        return Error{file, at, "must be wave or columns, is " + printable(text)};
      }
      return Ok{};
    case SettingValue::kColor: {
      glm::dvec3 color{0.0};
      size_t start = 0;
      for (int c = 0; c < 3; ++c) {
        const size_t comma = text.find(',', start);
        const bool last = c == 2;
        if (last != (comma == std::string::npos))
          return Error{file, at, "needs three numbers r,g,b, is " + printable(text)};
        const auto value = parse_number<double>(text.substr(start, comma - start));
        if (!value) return Error{file, at, "needs three numbers r,g,b, is " + printable(text)};
        color[c] = *value;
        start = comma + 1;
      }
      surface.fog.color = color;
      return Ok{};
    }
    case SettingValue::kNumber: {
      const auto value = parse_number<double>(text);
      if (!value) return Error{file, at, "must be a number, is " + printable(text)};
      double* field = setting->number ? setting->number(surface) : nullptr;
      if (field) *field = *value;
      return Ok{};
    }
  }
  return Ok{};
}

std::string surface_settings_help() {
  std::string text;
  for (const SurfaceSetting& s : kSurfaceSettings) {
    std::string line = std::string("  ") + s.key;
    line.resize(26, ' ');
    std::string what;
    if (s.value == SettingValue::kText) what = "text";
    if (s.value == SettingValue::kModel) what = "wave or columns";
    if (s.value == SettingValue::kColor) what = "r,g,b, each";
    if (*s.unit) what += (what.empty() ? "" : " ") + std::string(s.unit);
    if (s.range) what += (what.empty() ? "" : ", ") + s.range->text();
    text += line + what + "\n";
  }
  return text;
}

}  // namespace tarn::schema

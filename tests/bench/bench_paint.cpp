// tarn-bench paint: the editor model's brush on a big mask (issue 6's speed targets).
// - dab: one brush dab (stroke_to moved by exactly the dab spacing, radius/2) on a
//   size x size mask, 1 m per sample, brush radii 4 to 256 m; target <= 1 ms.
// - commit: end_stroke of strokes from a short drag to one that touches every tile, with the
//   undo of each; target <= 50 ms (the "met" column judges the median; max and first show
//   the hitches of a loaded machine and of fresh memory; dabs, with 1600 samples, are judged
//   by their 90th percentile).
// - undo bytes: what each committed stroke keeps (changed tiles x 2 x 64 x 64 x 2 bytes), next
//   to the bytes a whole-mask snapshot before and after would take.
// - fill: flood fill of the whole (flat, submerged) mask, the worst case, with its undo.
// - fill to spill: preview_spill and fill_to_spill (with its undo) on a cone-shaped hollow 1000
//   samples across inside a 5 m rim (a big lake), and on one that spans the mask (its spill
//   point the middle of an edge, so the basin is the inscribed disc, about 79 % of the samples:
//   the priority-flood's worst case); target <= 100 ms (median). Beside them the flood alone
//   (find_spill_basin) with the binary heap (the default) and with the bucketed queue, taken in
//   turn in the same run, so their ratio holds on a loaded machine.
// - level drag: one drag_level_to of a surface filling such a hollow, to half its spill level
//   and back up to it (the mask rebuilt from the seed each time).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench_suites.h"
#include "bench_timing.h"
#include "common/command_line.h"
#include "model/level_editor.h"

namespace tarn::bench {

namespace {

using editor::BrushMode;
using editor::LevelEditor;

constexpr double kDabTargetMs = 1.0;
constexpr double kCommitTargetMs = 50.0;
constexpr double kSpillTargetMs = 100.0;
// The hollow's slope: 2 cm per sample, so a 4096 mask's edge stands about 41 m above its floor.
constexpr double kHollowSlopeMPerSample = 0.02;

struct PaintOptions {
  std::optional<int> size;  // mask side, samples (1 m apart); default 4096, 512 with --quick
  bool quick = false;
  bool spill_only = false;  // only the fill-to-spill and level-drag rows
  std::string json_file;
};

// A flat terrain of size x size samples 1 m apart, an all-dry mask and one surface at 1 m.
Level flat_level(int size) {
  Level level;
  level.name = "bench";
  level.terrain.size_m = {size - 1.0, size - 1.0};
  level.terrain.height_m = {0.0, 100.0};
  Heightmap& map = level.terrain.heightmap;
  map.width = map.height = size;
  map.values.assign(static_cast<size_t>(size) * size, 0.0f);
  WaterMask& mask = level.water.mask;
  mask.width = mask.height = size;
  mask.ids.assign(static_cast<size_t>(size) * size, 0);
  WaterSurface surface;
  surface.id = 1;
  surface.name = "Water 1";
  surface.level_m = 1.0;
  level.water.surfaces.push_back(surface);
  return level;
}

// flat_level's terrain made a cone around the mask's centre (see the top), out to
// `radius_samples` and then a 4-sample rim 5 m higher with a plateau 2 m above the cone's brim
// beyond; a radius of 0 is the cone over the whole mask.
Level hollow_level(int size, double radius_samples) {
  Level level = flat_level(size);
  const double centre = (size - 1) / 2.0;
  const double range_m = level.terrain.height_m.y - level.terrain.height_m.x;
  const double brim_m = kHollowSlopeMPerSample * radius_samples;
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      const double r = std::hypot(i - centre, j - centre);
      const double height_m = radius_samples <= 0.0 || r <= radius_samples
                                  ? kHollowSlopeMPerSample * r
                              : r <= radius_samples + 4.0 ? brim_m + 5.0
                                                          : brim_m + 2.0;
      level.terrain.heightmap.values[static_cast<size_t>(j) * size + i] =
          static_cast<float>(height_m / range_m);
    }
  }
  return level;
}

struct SpillResult {
  std::string name;
  size_t samples = 0;
  double spill_level_m = 0.0;
  TimingStats preview, commit, undo, drag_down, drag_up;
  TimingStats flood_buckets, flood_heap;  // find_spill_basin alone, with each frontier
};

SpillResult measure_fill_to_spill(const std::string& name, int size, double radius_samples,
                                  int repeats) {
  LevelEditor editor(hollow_level(size, radius_samples));
  editor.select_surface(0);
  const double centre = (size - 1) / 2.0;
  const glm::dvec2 point{centre + 3.0, centre};
  SpillResult result;
  result.name = name;
  std::vector<double> preview_ms, commit_ms, undo_ms, down_ms, up_ms, buckets_ms, heap_ms;
  const Level& level = editor.level();
  for (int r = 0; r < repeats; ++r) {
    for (const SpillFrontier frontier : {SpillFrontier::kBinaryHeap, SpillFrontier::kBuckets}) {
      SpillOptions options;
      options.frontier = frontier;
      const double ms =
          time_ms([&] { (void)find_spill_basin(level.terrain, level.water.mask, point, options); });
      (frontier == SpillFrontier::kBuckets ? buckets_ms : heap_ms).push_back(ms);
    }
  }
  result.flood_buckets = timing_stats(std::move(buckets_ms));
  result.flood_heap = timing_stats(std::move(heap_ms));
  for (int r = 0; r < repeats; ++r) {
    preview_ms.push_back(time_ms([&] { editor.preview_spill(point, false); }));
    LevelEditor::SpillFillResult filled;
    commit_ms.push_back(time_ms([&] { filled = editor.fill_to_spill(point, false); }));
    if (filled.committed()) {
      result.samples = filled.fill->samples_changed;
      result.spill_level_m = filled.fill->basin.spill_level_m;
    }
    if (r + 1 < repeats) undo_ms.push_back(time_ms([&] { editor.undo(); }));
  }
  // The last fill stays: drag its level down to half and back up (snapping at the spill level).
  if (editor.begin_level_drag()) {
    for (int r = 0; r < repeats; ++r) {
      down_ms.push_back(time_ms([&] { editor.drag_level_to(result.spill_level_m / 2, false); }));
      up_ms.push_back(time_ms([&] { editor.drag_level_to(result.spill_level_m + 1.0, false); }));
    }
    editor.end_level_drag();
  }
  result.preview = timing_stats(std::move(preview_ms));
  result.commit = timing_stats(std::move(commit_ms));
  result.undo = timing_stats(std::move(undo_ms));
  result.drag_down = timing_stats(std::move(down_ms));
  result.drag_up = timing_stats(std::move(up_ms));
  return result;
}

struct DabResult {
  double radius_m = 0.0;
  TimingStats stats;
};

// Strokes along rows, each dab exactly one spacing (radius/2) from the last, so every
// stroke_to call is one dab. Each stroke is undone afterwards so every dab paints fresh samples.
DabResult measure_dabs(LevelEditor& editor, int size, double radius_m, int strokes,
                       int dabs_per_stroke) {
  std::vector<double> ms;
  const double spacing = 0.5 * radius_m;
  const double margin = radius_m + 2.0;
  for (int s = 0; s < strokes; ++s) {
    const double z = margin + std::fmod(s * (2.5 * radius_m + 7.0), size - 2.0 * margin);
    double x = margin;
    editor.begin_stroke(BrushMode::kPaint, radius_m);
    for (int d = 0; d < dabs_per_stroke; ++d) {
      ms.push_back(time_ms([&] { editor.stroke_to({x, z}); }));
      x += spacing;
      if (x > size - margin) x = margin;  // wrap to the row start (a zero-gap jump is one dab)
    }
    editor.end_stroke();
    editor.undo();
  }
  return {radius_m, timing_stats(std::move(ms))};
}

struct StrokeResult {
  std::string name;
  double radius_m = 0.0;
  int mouse_moves = 0;
  TimingStats commit;
  TimingStats commit_cpu;  // thread CPU time of the same commits
  TimingStats undo;
  size_t changed_tiles = 0;
  size_t undo_bytes = 0;
  size_t touched_tile_bytes = 0;  // changed tiles x (before + after) at 2 bytes per sample
};

// One stroke kind: `path` is the list of mouse positions; repeated `repeats` times.
StrokeResult measure_stroke(LevelEditor& editor, const std::string& name, double radius_m,
                            const std::vector<glm::dvec2>& path, int repeats) {
  StrokeResult result;
  result.name = name;
  result.radius_m = radius_m;
  result.mouse_moves = static_cast<int>(path.size());
  std::vector<double> commit_ms;
  std::vector<double> commit_cpu_ms;
  std::vector<double> undo_ms;
  for (int r = 0; r < repeats; ++r) {
    editor.begin_stroke(BrushMode::kPaint, radius_m);
    for (const glm::dvec2& p : path)
      editor.stroke_to(p);
    double cpu_ms = 0.0;
    commit_ms.push_back(time_ms([&] { cpu_ms = thread_cpu_ms([&] { editor.end_stroke(); }); }));
    commit_cpu_ms.push_back(cpu_ms);
    const editor::EditStep& step = editor.history().undo_step();
    result.changed_tiles = step.mask.tiles.size();
    result.undo_bytes = step.mask.memory_bytes();
    result.touched_tile_bytes = 0;
    for (const editor::TileDelta& tile : step.mask.tiles)
      result.touched_tile_bytes += 2u * 2u * static_cast<size_t>(tile.width) * tile.height;
    undo_ms.push_back(time_ms([&] { editor.undo(); }));
  }
  result.commit = timing_stats(std::move(commit_ms));
  result.commit_cpu = timing_stats(std::move(commit_cpu_ms));
  result.undo = timing_stats(std::move(undo_ms));
  return result;
}

// Mouse positions every `step_m` metres along straight segments through `corners`.
std::vector<glm::dvec2> mouse_path(const std::vector<glm::dvec2>& corners, double step_m) {
  std::vector<glm::dvec2> path{corners.front()};
  for (size_t k = 1; k < corners.size(); ++k) {
    const glm::dvec2 a = corners[k - 1];
    const glm::dvec2 b = corners[k];
    const int n = std::max(1, static_cast<int>(std::ceil(glm::length(b - a) / step_m)));
    for (int i = 1; i <= n; ++i)
      path.push_back(a + (b - a) * (static_cast<double>(i) / n));
  }
  return path;
}

void declare(CLI::App& app, PaintOptions& o) {
  apps::add_number(app, "--size", "N", o.size, apps::NumberRange{64.0, 8192.0},
                   "a mask side in samples", "mask side in samples (default 4096)");
  apps::add_flag(app, "--quick", o.quick,
                 "a 512 mask and few repeats (a smoke run; numbers mean little)");
  apps::add_flag(app, "--spill-only", o.spill_only,
                 "only the fill-to-spill and level-drag rows (the brush and fill rows left out)");
  apps::add_text(app, "--json", "FILE", o.json_file, "needs a file name",
                 "also write the results as JSON");
}

const apps::ToolInterface<PaintOptions> kPaintCommandLine{
    .usage = "tarn-bench paint [--size N] [--quick] [--spill-only] [--json FILE]",
    .about = "",
    .declare = declare,
};

int run_paint(const PaintOptions& options) {
  const int size = options.size.value_or(options.quick ? 512 : 4096);
  const int strokes = options.quick ? 2 : 8;
  const int dabs = options.quick ? 20 : 200;
  const int repeats = options.quick ? 1 : 7;

  LevelEditor editor(flat_level(size));

  std::vector<DabResult> dab_results;
  for (double radius_m : {4.0, 16.0, 64.0, 256.0}) {
    if (options.spill_only || 2.0 * radius_m + 8.0 >= size) continue;
    dab_results.push_back(measure_dabs(editor, size, radius_m, strokes, dabs));
  }

  const double s = size - 1.0;
  const double m = 20.0;
  std::vector<StrokeResult> stroke_results;
  if (!options.spill_only) {
    // A short drag: 40 mouse moves of 8 m, a 16 m brush.
    stroke_results.push_back(
        measure_stroke(editor, "short drag", 16.0,
                       mouse_path({{m + 100, m + 100}, {m + 420, m + 100}}, 8.0), repeats));
    // Corner to corner: the mask's diagonal, mouse every 40 m (fast drag, interpolated).
    stroke_results.push_back(measure_stroke(editor, "diagonal", 16.0,
                                            mouse_path({{m, m}, {s - m, s - m}}, 40.0), repeats));
    // A 64 m brush zigzagging over the whole mask, rows 100 m apart: touches every tile.
    std::vector<glm::dvec2> zigzag;
    for (double z = m; z <= s - m; z += 100.0) {
      zigzag.push_back({m, z});
      zigzag.push_back({s - m, z});
    }
    stroke_results.push_back(
        measure_stroke(editor, "whole mask", 64.0, mouse_path(zigzag, 40.0), repeats));
  }

  // Fill the whole mask (every sample below the level): the largest fill there can be.
  std::vector<double> fill_ms;
  std::vector<double> fill_undo_ms;
  size_t filled = 0;
  for (int r = 0; r < (options.spill_only ? 0 : options.quick ? 1 : 3); ++r) {
    fill_ms.push_back(time_ms([&] { filled = editor.flood_fill({s / 2, s / 2}, 1.0); }));
    fill_undo_ms.push_back(time_ms([&] { editor.undo(); }));
  }
  const TimingStats fill = timing_stats(fill_ms);
  const TimingStats fill_undo = timing_stats(fill_undo_ms);
  std::vector<SpillResult> spills;
  if (size > 1016)
    spills.push_back(
        measure_fill_to_spill("1000-sample hollow", size, 500.0, options.quick ? 2 : 5));
  spills.push_back(measure_fill_to_spill("whole-mask hollow", size, 0.0, options.quick ? 2 : 5));

  const size_t full_snapshot_bytes = 2u * 2u * static_cast<size_t>(size) * size;

  // Markdown.
  std::printf("### tarn-bench paint: %dx%d mask%s\n\n", size, size,
              options.quick ? " (quick)" : "");
  std::printf(
      "| operation | brush radius | samples | median ms | p90 ms | max ms | first ms | target |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n");
  for (const DabResult& d : dab_results) {
    std::printf("| dab | %.0f m | %d | %.4f | %.4f | %.4f | %.4f | ≤ %.0f ms: %s |\n", d.radius_m,
                d.stats.samples, d.stats.median_ms, d.stats.p90_ms, d.stats.max_ms,
                d.stats.first_ms, kDabTargetMs, d.stats.p90_ms <= kDabTargetMs ? "met" : "missed");
  }
  for (const StrokeResult& r : stroke_results) {
    std::printf("| commit stroke: %s | %.0f m | %d | %.3f | %.3f | %.3f | %.3f | ≤ %.0f ms: %s |\n",
                r.name.c_str(), r.radius_m, r.commit.samples, r.commit.median_ms, r.commit.p90_ms,
                r.commit.max_ms, r.commit.first_ms, kCommitTargetMs,
                r.commit.median_ms <= kCommitTargetMs ? "met" : "missed");
  }
  for (const StrokeResult& r : stroke_results) {
    std::printf("| undo stroke: %s | %.0f m | %d | %.3f | %.3f | %.3f | %.3f | – |\n",
                r.name.c_str(), r.radius_m, r.undo.samples, r.undo.median_ms, r.undo.p90_ms,
                r.undo.max_ms, r.undo.first_ms);
  }
  if (!options.spill_only) {
    std::printf("| fill whole mask (%zu samples) | – | %d | %.1f | %.1f | %.1f | %.1f | – |\n",
                filled, fill.samples, fill.median_ms, fill.p90_ms, fill.max_ms, fill.first_ms);
    std::printf("| undo fill | – | %d | %.2f | %.2f | %.2f | %.2f | – |\n", fill_undo.samples,
                fill_undo.median_ms, fill_undo.p90_ms, fill_undo.max_ms, fill_undo.first_ms);
  }
  auto spill_row = [](const std::string& name, const char* what, size_t samples,
                      const TimingStats& t, bool judged) {
    std::printf("| %s, %s (%zu samples) | – | %d | %.1f | %.1f | %.1f | %.1f | %s |\n", what,
                name.c_str(), samples, t.samples, t.median_ms, t.p90_ms, t.max_ms, t.first_ms,
                !judged                         ? "–"
                : t.median_ms <= kSpillTargetMs ? "≤ 100 ms: met"
                                                : "≤ 100 ms: missed");
  };
  for (const SpillResult& spill : spills) {
    spill_row(spill.name, "priority flood, binary heap (the default)", spill.samples,
              spill.flood_heap, true);
    spill_row(spill.name, "priority flood, bucketed queue", spill.samples, spill.flood_buckets,
              false);
    spill_row(spill.name, "fill to spill: preview", spill.samples, spill.preview, true);
    spill_row(spill.name, "fill to spill: commit", spill.samples, spill.commit, true);
    spill_row(spill.name, "fill to spill: undo", spill.samples, spill.undo, false);
    spill_row(spill.name, "level drag to half the spill level", spill.samples, spill.drag_down,
              false);
    spill_row(spill.name, "level drag back to the spill level", spill.samples, spill.drag_up,
              false);
  }
  std::printf("\n");

  std::printf(
      "| stroke | brush radius | mouse moves | changed tiles | undo bytes | "
      "bytes / changed tile | vs whole-mask before+after |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const StrokeResult& r : stroke_results) {
    const double per_tile =
        r.changed_tiles ? static_cast<double>(r.undo_bytes) / static_cast<double>(r.changed_tiles)
                        : 0.0;
    std::printf(
        "| %s | %.0f m | %d | %zu | %zu | %.0f | %.2f%% |\n", r.name.c_str(), r.radius_m,
        r.mouse_moves, r.changed_tiles, r.undo_bytes, per_tile,
        100.0 * static_cast<double>(r.undo_bytes) / static_cast<double>(full_snapshot_bytes));
  }

  if (!options.json_file.empty()) {
    auto stats_json = [](const TimingStats& t) {
      return nlohmann::ordered_json{{"samples", t.samples}, {"median_ms", t.median_ms},
                                    {"p90_ms", t.p90_ms},   {"max_ms", t.max_ms},
                                    {"min_ms", t.min_ms},   {"first_ms", t.first_ms}};
    };
    nlohmann::ordered_json root;
    root["suite"] = "paint";
    root["mask_size"] = size;
    root["quick"] = options.quick;
    root["undo_tile_side"] = editor::kUndoTileSide;
    root["dab_target_ms"] = kDabTargetMs;
    root["commit_target_ms"] = kCommitTargetMs;
    root["dabs"] = nlohmann::ordered_json::array();
    for (const DabResult& d : dab_results)
      root["dabs"].push_back({{"radius_m", d.radius_m}, {"timing", stats_json(d.stats)}});
    root["strokes"] = nlohmann::ordered_json::array();
    for (const StrokeResult& r : stroke_results) {
      root["strokes"].push_back({{"name", r.name},
                                 {"radius_m", r.radius_m},
                                 {"mouse_moves", r.mouse_moves},
                                 {"commit", stats_json(r.commit)},
                                 {"commit_thread_cpu", stats_json(r.commit_cpu)},
                                 {"undo", stats_json(r.undo)},
                                 {"changed_tiles", r.changed_tiles},
                                 {"undo_bytes", r.undo_bytes},
                                 {"changed_tile_bytes", r.touched_tile_bytes},
                                 {"whole_mask_before_after_bytes", full_snapshot_bytes}});
    }
    root["fill"] = {
        {"samples_filled", filled}, {"fill", stats_json(fill)}, {"undo", stats_json(fill_undo)}};
    root["fill_to_spill_target_ms"] = kSpillTargetMs;
    root["fill_to_spill"] = nlohmann::ordered_json::array();
    for (const SpillResult& spill : spills) {
      root["fill_to_spill"].push_back({{"name", spill.name},
                                       {"samples_filled", spill.samples},
                                       {"spill_level_m", spill.spill_level_m},
                                       {"preview", stats_json(spill.preview)},
                                       {"commit", stats_json(spill.commit)},
                                       {"undo", stats_json(spill.undo)},
                                       {"level_drag_down", stats_json(spill.drag_down)},
                                       {"level_drag_up", stats_json(spill.drag_up)},
                                       {"flood_bucketed_queue", stats_json(spill.flood_buckets)},
                                       {"flood_binary_heap", stats_json(spill.flood_heap)}});
    }
    std::ofstream out(options.json_file, std::ios::binary);
    out << root.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "error: %s: cannot write\n", options.json_file.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace

int run_paint_suite(std::span<const std::string> args) {
  return apps::run_tool(kPaintCommandLine, {args.begin(), args.end()}, run_paint);
}

}  // namespace tarn::bench

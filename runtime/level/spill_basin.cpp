#include "level/spill_basin.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace tarn {

namespace {

// One frontier entry: a sample's height and its row-major index. Both frontiers below take
// the lowest, ties to the smaller index, so the flood's result never depends on which one runs
// nor on a queue's internals.
using FrontierEntry = std::pair<double, uint32_t>;

// The reference frontier: one binary heap over every entry, O(log n) a push or pop.
class HeapFrontier {
 public:
  explicit HeapFrontier(const Terrain& /*terrain*/) {}
  bool empty() const { return heap_.empty(); }
  void push(FrontierEntry entry) { heap_.push(entry); }
  FrontierEntry pop() {
    const FrontierEntry lowest = heap_.top();
    heap_.pop();
    return lowest;
  }

 private:
  std::priority_queue<FrontierEntry, std::vector<FrontierEntry>, std::greater<>> heap_;
};

// The bucketed frontier (not the default, see SpillFrontier): 65536 buckets over the terrain's
// height range, one per step of a 16-bit heightmap, each a small binary heap of its entries, and a
// two-level bitmap of the buckets that hold any. The bucket is a non-decreasing function of the
// height, so the lowest entry is the lowest of the first non-empty bucket: the same entry, ties
// included, the heap above would give. A pop finds that bucket in at most 17 word reads; within a
// bucket only entries of nearly the same height meet (on a 16-bit map, only equal heights: the heap
// then orders them by index alone), so a push or pop costs O(log k) in a bucket of k entries
// instead of O(log n) in a heap over the whole frontier, and walks small arrays.
class BucketFrontier {
 public:
  static constexpr int kBuckets = 65536;

  explicit BucketFrontier(const Terrain& terrain) : buckets_(kBuckets) {
    // The height range: that of sample values 0 and 1, which 8- and 16-bit maps stay within;
    // a float map's values may lie anywhere, so its own range (what lies outside the range
    // only shares the end buckets: slower, still exact).
    double lowest = std::min(terrain.height_m.x, terrain.height_m.y);
    double highest = std::max(terrain.height_m.x, terrain.height_m.y);
    const Heightmap& map = terrain.heightmap;
    if (map.format == SampleFormat::kHalf || map.format == SampleFormat::kFloat) {
      const auto [low, high] = std::minmax_element(map.values.begin(), map.values.end());
      if (low != map.values.end()) {
        const double a = terrain.height_m.x + (terrain.height_m.y - terrain.height_m.x) * *low;
        const double b = terrain.height_m.x + (terrain.height_m.y - terrain.height_m.x) * *high;
        lowest = std::min(a, b);
        highest = std::max(a, b);
      }
    }
    lowest_m_ = lowest;
    const double range_m = highest - lowest;
    buckets_per_m_ = range_m > 0.0 && std::isfinite(range_m) ? (kBuckets - 1) / range_m : 0.0;
  }
  bool empty() const { return size_ == 0; }
  void push(FrontierEntry entry) {
    const size_t b = bucket_of(entry.first);
    std::vector<FrontierEntry>& bucket = buckets_[b];
    bucket.push_back(entry);
    std::push_heap(bucket.begin(), bucket.end(), std::greater<>());
    occupied_[b / 64] |= uint64_t{1} << (b % 64);
    occupied_words_[b / 4096] |= uint64_t{1} << (b / 64 % 64);
    ++size_;
  }
  // The lowest entry; the frontier must not be empty.
  FrontierEntry pop() {
    size_t summary = 0;
    while (occupied_words_[summary] == 0)
      ++summary;
    const size_t word =
        summary * 64 + static_cast<size_t>(std::countr_zero(occupied_words_[summary]));
    const size_t b = word * 64 + static_cast<size_t>(std::countr_zero(occupied_[word]));
    std::vector<FrontierEntry>& bucket = buckets_[b];
    std::pop_heap(bucket.begin(), bucket.end(), std::greater<>());
    const FrontierEntry lowest = bucket.back();
    bucket.pop_back();
    if (bucket.empty()) {
      occupied_[word] &= ~(uint64_t{1} << (b % 64));
      if (occupied_[word] == 0) occupied_words_[summary] &= ~(uint64_t{1} << (word % 64));
    }
    --size_;
    return lowest;
  }

 private:
  // Rounded, so each step of a 16-bit map lands in its own bucket despite the float error of
  // its world height; clamped (NaN to the first), so any height has one.
  size_t bucket_of(double height_m) const {
    const double b = (height_m - lowest_m_) * buckets_per_m_ + 0.5;
    if (!(b > 0.0)) return 0;
    return b >= kBuckets - 1 ? kBuckets - 1 : static_cast<size_t>(b);
  }

  std::vector<std::vector<FrontierEntry>> buckets_;
  std::array<uint64_t, kBuckets / 64> occupied_{};             // bit b: bucket b holds entries
  std::array<uint64_t, kBuckets / 64 / 64> occupied_words_{};  // bit w: occupied_[w] != 0
  double lowest_m_ = 0.0;
  double buckets_per_m_ = 0.0;
  size_t size_ = 0;
};

template <typename Frontier>
std::optional<SpillBasin> flood_spill_basin(const Terrain& terrain, const WaterMask& mask,
                                            glm::dvec2 point_m, const SpillOptions& options);

}  // namespace

std::optional<SpillBasin> find_spill_basin(const Terrain& terrain, const WaterMask& mask,
                                           glm::dvec2 point_m, const SpillOptions& options) {
  if (options.frontier == SpillFrontier::kBinaryHeap)
    return flood_spill_basin<HeapFrontier>(terrain, mask, point_m, options);
  return flood_spill_basin<BucketFrontier>(terrain, mask, point_m, options);
}

namespace {

template <typename Frontier>
std::optional<SpillBasin> flood_spill_basin(const Terrain& terrain, const WaterMask& mask,
                                            glm::dvec2 point_m, const SpillOptions& options) {
  const int width = terrain.heightmap.width;
  const int height = terrain.heightmap.height;
  if (width < 2 || height < 2 || mask.width != width || mask.height != height) return std::nullopt;
  if (!on_terrain(terrain, point_m)) return std::nullopt;
  const size_t count = static_cast<size_t>(width) * height;
  auto is_wall = [&](size_t index) {
    const uint16_t id = mask.ids[index];
    return options.other_surfaces_are_walls && id != 0 && id != options.own_id;
  };
  auto height_at = [&](size_t index) {
    return terrain.sample_height_m(static_cast<int>(index % width),
                                   static_cast<int>(index / width));
  };
  auto on_edge = [&](size_t index) {
    const size_t i = index % width;
    const size_t j = index / width;
    return i == 0 || j == 0 || i == static_cast<size_t>(width) - 1 ||
           j == static_cast<size_t>(height) - 1;
  };
  // Calls visit(neighbour index) for each of the 4 neighbours inside the grid.
  auto for_each_neighbour = [&](size_t index, auto&& visit) {
    const size_t i = index % width;
    const size_t j = index / width;
    if (i > 0) visit(index - 1);
    if (i + 1 < static_cast<size_t>(width)) visit(index + 1);
    if (j > 0) visit(index - width);
    if (j + 1 < static_cast<size_t>(height)) visit(index + width);
  };

  SpillBasin basin;
  basin.seed = nearest_sample(terrain, point_m);
  const size_t seed = static_cast<size_t>(basin.seed.y) * width + basin.seed.x;
  if (is_wall(seed)) return std::nullopt;

  // Priority-flood from the seed up to the first pass above it (see the header).
  std::vector<uint8_t> entered(count, 0);
  Frontier frontier(terrain);
  const double seed_height_m = height_at(seed);
  double level_m = seed_height_m;
  // The height the water must stand above: the seed's, or the rim of the shallow pit it lies in.
  double reference_m = seed_height_m;
  double lowest_m = seed_height_m;  // the lowest sample taken
  size_t pass = seed;
  frontier.push({seed_height_m, static_cast<uint32_t>(seed)});
  entered[seed] = 1;
  // The samples below `level_m` reached from `first` (already entered): true, with them entered
  // and their rim pushed, when they are closed all round above the level and no deeper than
  // options.pit_depth_tolerance_m; false as soon as they reach the edge or go deeper.
  std::vector<size_t> pit;
  auto absorb_shallow_pit = [&](size_t first, double level) {
    pit.assign(1, first);
    std::vector<FrontierEntry> rim;
    for (size_t k = 0; k < pit.size(); ++k) {
      const size_t index = pit[k];
      if (on_edge(index) || level - height_at(index) > options.pit_depth_tolerance_m) return false;
      for_each_neighbour(index, [&](size_t next) {
        if (entered[next] || is_wall(next)) return;
        entered[next] = 1;
        const double next_height_m = height_at(next);
        if (next_height_m < level) {
          pit.push_back(next);
        } else {
          rim.push_back({next_height_m, static_cast<uint32_t>(next)});
        }
      });
    }
    for (const FrontierEntry& entry : rim)
      frontier.push(entry);
    return true;
  };
  while (!frontier.empty()) {
    const auto [sample_height_m, index] = frontier.pop();
    // Lower ground once the water stands over the reference: over the pass at `pass`. Into
    // another basin, unless the lake so far or what lies below the level beyond is a pit too
    // shallow to count.
    if (sample_height_m < level_m && level_m > reference_m) {
      if (level_m - lowest_m <= options.pit_depth_tolerance_m) {
        // The seed lies in such a pit: the lake must stand above its rim; run on downhill.
        reference_m = level_m;
      } else if (absorb_shallow_pit(index, level_m)) {
        continue;  // it fills, the lake goes on rising; its rim joins the frontier
      } else {
        break;
      }
    }
    lowest_m = std::min(lowest_m, sample_height_m);
    if (sample_height_m > level_m) {
      level_m = sample_height_m;
      pass = index;
    }
    if (on_edge(index)) {
      // Off the map: over its edge sample if the water stands over the seed by then, else the
      // seed drains to the edge and lies in no hollow.
      if (level_m <= reference_m) level_m = seed_height_m;
      pass = index;
      basin.spills_off_edge = true;
      break;
    }
    for_each_neighbour(index, [&](size_t next) {
      if (entered[next] || is_wall(next)) return;
      entered[next] = 1;
      frontier.push({height_at(next), static_cast<uint32_t>(next)});
    });
  }
  // An exhausted frontier means walls closed the region all round: it fills to its highest
  // ground, the level reached.
  basin.spill_level_m = level_m;
  basin.spill_sample = {static_cast<int>(pass % width), static_cast<int>(pass / width)};

  // The filled samples: below the spill level and connected to the seed through such samples.
  if (!(seed_height_m < level_m)) return basin;
  std::fill(entered.begin(), entered.end(), uint8_t{0});
  std::vector<size_t> stack{seed};
  entered[seed] = 1;
  while (!stack.empty()) {
    const size_t index = stack.back();
    stack.pop_back();
    basin.samples.push_back(static_cast<uint32_t>(index));
    basin.bounds.add(static_cast<int>(index % width), static_cast<int>(index / width));
    for_each_neighbour(index, [&](size_t next) {
      if (entered[next] || is_wall(next) || !(height_at(next) < level_m)) return;
      entered[next] = 1;
      stack.push_back(next);
    });
  }
  return basin;
}

}  // namespace

}  // namespace tarn

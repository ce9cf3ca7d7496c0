#include "ui/busy_stages.h"

#include <chrono>
#include <cstdio>
#include <utility>

namespace tarn::editor {

void BusyStages::start(std::string title, std::vector<Stage> stages) {
  title_ = std::move(title);
  stages_ = std::move(stages);
  next_ = 0;
  shown_ = false;
  stage_seconds_.clear();
  ++generation_;
}

std::string BusyStages::status_line() const {
  if (!active()) return {};
  return title_ + ": " + stages_[next_].label + " (" + std::to_string(next_ + 1) + "/" +
         std::to_string(stages_.size()) + ")";
}

bool BusyStages::run_shown_stage() {
  if (!active() || !shown_) return false;
  shown_ = false;
  // The stage may start other work (start()) or cancel(): take it out before running it.
  const std::function<void()> run = std::move(stages_[next_].run);
  ++next_;
  const uint64_t generation = generation_;
  const auto begin = std::chrono::steady_clock::now();
  if (run) run();
  if (generation == generation_)  // not replaced by work the stage started
    stage_seconds_.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
  return true;
}

std::string BusyStages::timing_summary() const {
  std::string summary;
  for (size_t k = 0; k < stage_seconds_.size() && k < stages_.size(); ++k) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, " %.2f s", stage_seconds_[k]);
    summary += (k > 0 ? ", " : "") + stages_[k].label + seconds;
  }
  return summary;
}

}  // namespace tarn::editor

#include "ui/editor_state.h"

namespace tarn::editor {

void SchedulePreview::record(const reflect::CapturePlan& plan) {
  last_plan = plan;
  std::map<int, std::deque<float>> history;
  for (const reflect::GroupPlan& group : last_plan.groups) {
    std::deque<float>& samples = history[group.id];
    if (auto it = priority_history.find(group.id); it != priority_history.end())
      samples = std::move(it->second);
    samples.push_back(static_cast<float>(group.priority));
    while (samples.size() > kHistoryFrames)
      samples.pop_front();
  }
  priority_history = std::move(history);
}

}  // namespace tarn::editor

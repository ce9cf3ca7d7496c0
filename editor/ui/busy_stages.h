#pragma once
// Long work cut into stages run between frames, so the status line says what runs while it
// runs: opening or saving Big Valley (4097² heightmap and mask) takes seconds. The frame that
// names a stage is drawn and shown before the stage starts; while a stage runs the window keeps
// that frame ("opening big-valley: reading level files (1/3)"). Input is ignored while work is
// staged (the panels are drawn disabled), so nothing edits the level between its stages.
// Plain C++ (no GL, no ImGui), unit-tested in tests/unit/busy_stages_test.cpp.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tarn::editor {

class BusyStages {
 public:
  struct Stage {
    std::string label;          // "reading level files"
    std::function<void()> run;  // may call cancel() to drop the stages after it
  };
  // Replaces any unfinished work. `title`: what the whole is, "opening big-valley".
  void start(std::string title, std::vector<Stage> stages);
  bool active() const { return next_ < stages_.size(); }
  // "opening big-valley: reading level files (1/3)"; empty when idle.
  std::string status_line() const;
  // Call once a frame showing status_line() reached the screen.
  void frame_shown() { shown_ = active(); }
  // Runs the stage the shown frame named, if one was shown since the last stage ran. Returns
  // whether one ran.
  bool run_shown_stage();
  // Drops the stages not run yet.
  void cancel() { next_ = stages_.size(); }
  // Seconds each stage of the last work took, in order (for the summary on stdout).
  const std::vector<double>& stage_seconds() const { return stage_seconds_; }
  const std::string& title() const { return title_; }
  // "reading level files 3.1 s, building the mask overlay 1.2 s, ..." of the last work.
  std::string timing_summary() const;

 private:
  std::string title_;
  std::vector<Stage> stages_;
  size_t next_ = 0;
  bool shown_ = false;
  std::vector<double> stage_seconds_;
  uint64_t generation_ = 0;  // grows with every start()
};

}  // namespace tarn::editor

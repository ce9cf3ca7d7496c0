#pragma once
// The status bar's message and why it is shown. Most messages report something that happened
// ("saved ...", "undid Paint (Pond 3)") and stay until the next one. Others describe a state
// ("tarn-viewer playing ...", "click the terrain where the new surface goes") and must go
// when that state ends, however it ends (the viewer closed, Esc, the button pressed again, the
// click made): those are shown with their cause, and once a frame the session says which
// causes still hold. GL-free and ImGui-free, unit-tested headless.

#include <string>

namespace tarn::editor {

enum class StatusCause {
  kNone,            // an event's message: stays until replaced
  kViewerPlaying,   // a tarn-viewer the editor started is running
  kPlacingSurface,  // New surface is armed: the next click adds one
  kPlacingProp,     // Place prop is armed
  kMovingProp,      // Move with mouse is armed or its drag runs
  kLevelDrag,       // a level drag runs
};

// Which causes hold this frame.
struct StatusCauses {
  bool viewer_playing = false;
  bool placing_surface = false;
  bool placing_prop = false;
  bool moving_prop = false;
  bool level_drag = false;
  bool holds(StatusCause cause) const;
};

class StatusLine {
 public:
  // An event's message, shown until the next one.
  void show(std::string text) { show_while(std::move(text), StatusCause::kNone); }
  // A message that goes once `cause` no longer holds.
  void show_while(std::string text, StatusCause cause);
  void clear() { show({}); }
  // Once a frame: a message whose cause has ended is cleared.
  void update(const StatusCauses& causes);

  const std::string& text() const { return text_; }
  StatusCause cause() const { return cause_; }
  bool is_error() const { return text_.starts_with("error"); }

 private:
  std::string text_;
  StatusCause cause_ = StatusCause::kNone;
};

}  // namespace tarn::editor

#include "ui/status_line.h"

#include <utility>

namespace tarn::editor {

bool StatusCauses::holds(StatusCause cause) const {
  switch (cause) {
    case StatusCause::kNone:
      return true;
    case StatusCause::kViewerPlaying:
      return viewer_playing;
    case StatusCause::kPlacingSurface:
      return placing_surface;
    case StatusCause::kPlacingProp:
      return placing_prop;
    case StatusCause::kMovingProp:
      return moving_prop;
    case StatusCause::kLevelDrag:
      return level_drag;
  }
  return false;
}

void StatusLine::show_while(std::string text, StatusCause cause) {
  text_ = std::move(text);
  cause_ = cause;
}

void StatusLine::update(const StatusCauses& causes) {
  if (!causes.holds(cause_)) clear();
}

}  // namespace tarn::editor

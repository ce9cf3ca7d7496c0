#pragma once
// tarn-viewer: loads a level and shows it in a window, or renders it headless.

#include "viewer/viewer_options.h"

namespace tarn::viewer {

// Returns the process exit code; errors are printed as one `error: ...` line on stderr.
int run_viewer(const ViewerOptions& options);

}  // namespace tarn::viewer

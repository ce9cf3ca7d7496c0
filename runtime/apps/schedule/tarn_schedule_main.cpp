// tarn-schedule: the reflection scheduler alone along a camera path, writing its trace.
#include <cstdio>

#include "schedule/schedule_run.h"

int main(int argc, char** argv) {
  auto options =
      tarn::schedule::parse_schedule_options(std::vector<std::string>(argv + 1, argv + argc));
  if (!options) {
    std::fprintf(stderr, "error: %s\n", options.error().message().c_str());
    return 1;
  }
  if (options->help) {
    std::fputs(tarn::schedule::schedule_usage().c_str(), stdout);
    return 0;
  }
  return tarn::schedule::run_schedule(*options);
}

// tarn-schedule: the reflection scheduler alone along a camera path, writing its trace.
#include "schedule/schedule_run.h"

int main(int argc, char** argv) {
  return tarn::apps::run_tool(tarn::schedule::kScheduleCommandLine, argc, argv,
                              tarn::schedule::run_schedule);
}

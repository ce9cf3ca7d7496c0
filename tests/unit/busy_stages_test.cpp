// The editor's staged long work (opening and saving big levels, editor/ui/busy_stages.h): a
// stage runs only after a frame naming it was shown, the status line counts the stages, and a
// stage can drop the rest.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ui/busy_stages.h"

namespace tarn::editor {
namespace {

TEST(BusyStages, EachStageRunsAfterAFrameNamedItAndTheStatusLineCounts) {
  BusyStages busy;
  EXPECT_FALSE(busy.active());
  EXPECT_EQ(busy.status_line(), "");
  std::vector<std::string> ran;
  busy.start("opening big-valley", {{"reading level files", [&] { ran.push_back("read"); }},
                                    {"building the mask overlay", [&] { ran.push_back("mask"); }}});
  EXPECT_TRUE(busy.active());
  EXPECT_EQ(busy.status_line(), "opening big-valley: reading level files (1/2)");
  EXPECT_FALSE(busy.run_shown_stage());  // no frame has shown that line yet
  EXPECT_TRUE(ran.empty());
  busy.frame_shown();
  EXPECT_TRUE(busy.run_shown_stage());
  EXPECT_EQ(ran, std::vector<std::string>{"read"});
  EXPECT_EQ(busy.status_line(), "opening big-valley: building the mask overlay (2/2)");
  EXPECT_FALSE(busy.run_shown_stage());  // the second stage's line is not on screen yet
  busy.frame_shown();
  EXPECT_TRUE(busy.run_shown_stage());
  EXPECT_EQ(ran, (std::vector<std::string>{"read", "mask"}));
  EXPECT_FALSE(busy.active());
  EXPECT_EQ(busy.status_line(), "");
  EXPECT_EQ(busy.stage_seconds().size(), 2u);
  EXPECT_NE(busy.timing_summary().find("reading level files"), std::string::npos);
}

TEST(BusyStages, AStageThatFailsDropsTheRest) {
  BusyStages busy;
  int later_runs = 0;
  busy.start("opening x", {{"reading level files", [&] { busy.cancel(); }},
                           {"building the world", [&] { ++later_runs; }}});
  busy.frame_shown();
  EXPECT_TRUE(busy.run_shown_stage());
  EXPECT_FALSE(busy.active());
  busy.frame_shown();
  EXPECT_FALSE(busy.run_shown_stage());
  EXPECT_EQ(later_runs, 0);
}

TEST(BusyStages, AStageMayStartOtherWork) {
  BusyStages busy;
  bool saved = false;
  busy.start("quitting",
             {{"asking", [&] {
                 busy.start("saving x", {{"writing level files", [&] { saved = true; }}});
               }}});
  busy.frame_shown();
  EXPECT_TRUE(busy.run_shown_stage());
  EXPECT_EQ(busy.status_line(), "saving x: writing level files (1/1)");
  EXPECT_TRUE(busy.stage_seconds().empty());  // the new work's timings start empty
  busy.frame_shown();
  EXPECT_TRUE(busy.run_shown_stage());
  EXPECT_TRUE(saved);
}

}  // namespace
}  // namespace tarn::editor

#pragma once
// The editor document tests' shared set-up: a small level saved in a scratch folder, a
// recovery root beside it, and helpers to open it and paint into it.

#include <gtest/gtest.h>

#include <filesystem>

#include "level/level_io.h"
#include "level_fixture.h"
#include "model/document.h"

namespace tarn::editor {

struct DocumentFixture : ::testing::Test {
  tarn::testing::ScratchDir dir;
  std::filesystem::path level_folder = dir / "pond";
  SessionConfig config;

  void SetUp() override {
    ASSERT_TRUE(save_level(tarn::testing::make_small_level(), level_folder).ok());
    config.recovery_root = dir / "recovery";
  }
  Document open_document(double now_s = 0.0) { return open_document_at(level_folder, now_s); }
  Document open_document_at(const std::filesystem::path& folder, double now_s = 0.0) {
    auto document = Document::open(folder, config, now_s);
    EXPECT_TRUE(document.ok()) << document.error().message();
    return std::move(document.value());
  }
  // One stroke of the Paint brush (2 m) on the selected surface at `point_m`.
  static void paint(Document& document, glm::dvec2 point_m) {
    document.editor().begin_stroke(BrushMode::kPaint, 2.0);
    document.editor().stroke_to(point_m);
    document.editor().end_stroke();
  }
};

}  // namespace tarn::editor

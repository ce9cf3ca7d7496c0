#pragma once
// One headless OpenGL context for a whole test suite (EGL surfaceless; llvmpipe works).

#include <gtest/gtest.h>

#include <memory>

#include "gl/gl_context.h"

namespace tarn::testing {

class GlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto context = gl::HeadlessContext::create();
    ASSERT_TRUE(context.ok()) << context.error().message();
    context_ = std::move(*context);
  }
  static void TearDownTestSuite() { context_.reset(); }
  void SetUp() override { ASSERT_TRUE(context_) << "no headless OpenGL context"; }

 private:
  static inline std::unique_ptr<gl::HeadlessContext> context_;
};

}  // namespace tarn::testing

#pragma once
// One headless OpenGL context for a whole test suite (EGL surfaceless; llvmpipe works). Every
// test fails when it made a GL error.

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
  void SetUp() override {
    ASSERT_TRUE(context_) << "no headless OpenGL context";
    errors_before_ = context_->gl_errors().count();
  }
  void TearDown() override {
    if (!context_) return;
    EXPECT_EQ(context_->gl_errors().count(), errors_before_)
        << "GL errors (printed above as 'gl error:'), the first: " << context_->gl_errors().first();
  }
  static const gl::GlErrorLog& context_errors() { return context_->gl_errors(); }
  size_t errors_before_ = 0;

 private:
  static inline std::unique_ptr<gl::HeadlessContext> context_;
};

}  // namespace tarn::testing

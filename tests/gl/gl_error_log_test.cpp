// The KHR_debug error log every context installs: a failed GL call is counted (and the GL test
// fixture then fails the test that made it).

#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include "gl/gl_objects.h"
#include "gl_test_context.h"

namespace tarn::gl {
namespace {

class GlErrorLogTest : public testing::GlTest {};

TEST_F(GlErrorLogTest, CountsAFailedCallAndKeepsItsMessage) {
  const size_t before = errors_before_;
  Texture texture = make_texture(GL_TEXTURE_2D);
  // A negative size is GL_INVALID_VALUE (as a 100,002-wide grid is on most drivers).
  glTextureStorage2D(texture.get(), 1, GL_R32F, -4, 4);
  glFinish();
  ASSERT_EQ(context_errors().count(), before + 1);
  EXPECT_FALSE(context_errors().first().empty());
  EXPECT_FALSE(check_no_gl_errors(context_errors()).ok());
  EXPECT_EQ(describe_gl_errors(context_errors()).find(" GL error"),
            std::to_string(before + 1).size());
  errors_before_ = context_errors().count();  // this test's error was the point
}

}  // namespace
}  // namespace tarn::gl

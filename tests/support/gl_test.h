// gl_test.h — the fixture of a GL test suite: one headless context for the suite (gl_test_context.h),
// current before every test; after every test, a GL error left behind fails it.
//
// A suite with its own SetUp or TearDown calls GlTest::SetUp() first and GlTest::TearDown() last.
#pragma once

#include "gl_test_context.h"

#include "shadelab/gl_api.h"
#include "shadelab/gl_objects.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace shadelab {

class GlTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = createTestContext(); }
    static void TearDownTestSuite() { context_.reset(); }
    void SetUp() override { context_->makeCurrent(); }
    void TearDown() override { expectNoGlError("the test"); }

    // Fails the test when GL has an error pending; `after` says what was done last.
    static void expectNoGlError(const std::string& after) {
        const GLenum error = glGetError();
        EXPECT_EQ(error, static_cast<GLenum>(GL_NO_ERROR)) << gl::glErrorName(error) << " after " << after;
    }

    inline static std::unique_ptr<GlContext> context_;
};

}  // namespace shadelab

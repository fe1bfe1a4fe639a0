// gl_profile.h — the one home of the GL profile the core is built for.
//
// As in sokol_gfx (SOKOL_GLCORE / SOKOL_GLES3), one define picks the profile and the rest of the code
// does not know which it got:
//   default               OpenGL 4.1 core, GLSL 4.10; the functions come from glad's table, loaded
//                         through the current context's getProcAddress (gl_loader.h)
//   SHADELAB_GL_ES3 = 1   OpenGL ES 3.0 as WebGL2 gives it, GLSL ES 3.00; the functions are linked
//                         directly (<GLES3/gl3.h>). Emscripten builds pick it.
// What differs lives here: the shaders' first lines (the #version line, the precisions and the
// feature switches the shared sources test), Dear ImGui's GLSL version string, and the few features
// WebGL2 lacks, as constants the callers test. Beyond this header only gl_api.h (which header declares
// the functions) and gl_loader.cpp (whether there is a table to load) read SHADELAB_GL_ES3.
#pragma once

#if !defined(SHADELAB_GL_ES3)
#if defined(__EMSCRIPTEN__)
#define SHADELAB_GL_ES3 1
#else
#define SHADELAB_GL_ES3 0
#endif
#endif

namespace shadelab::gl_profile {

inline constexpr bool kEs3 = SHADELAB_GL_ES3 == 1;

// Source string 0 of every shader stage the core compiles starts with this; the variant's #define block
// follows. The #version line must come first. GLSL ES gives fragment shaders no default float
// precision and only mediump ints, so both are set to highp (the desktop's 32-bit floats and ints).
// HAS_PRIMITIVE_ID: whether gl_PrimitiveID exists (GLSL ES 3.00 has none); surface.frag's debug
// outputs write triangle id 0, "unknown", without it.
inline constexpr const char* kShaderPrelude =
    kEs3 ? "#version 300 es\nprecision highp float;\nprecision highp int;\n#define HAS_PRIMITIVE_ID 0\n"
         : "#version 410 core\n#define HAS_PRIMITIVE_ID 1\n";

// The context version a window asks for (GLFW's hints; Emscripten's GLFW makes 3.0 a WebGL2 context).
inline constexpr int kContextMajor = kEs3 ? 3 : 4;
inline constexpr int kContextMinor = kEs3 ? 0 : 1;

// The version line Dear ImGui's OpenGL3 backend compiles its own shaders with.
inline constexpr const char* kImGuiGlslVersion = kEs3 ? "#version 300 es" : "#version 410 core";

// Whether glEnable(GL_PROGRAM_POINT_SIZE) exists. ES always takes gl_PointSize from the vertex stage
// and rejects the enum.
inline constexpr bool kHasProgramPointSizeSwitch = !kEs3;

}  // namespace shadelab::gl_profile

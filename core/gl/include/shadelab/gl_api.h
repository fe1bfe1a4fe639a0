// gl_api.h — the one include for GL functions and enums: the GL code, the GL tests, and the explorer
//
// The profile (gl_profile.h) picks where the declarations come from:
//   - GL 4.1 core: the loader that glad generates at build time. Each gl* name is a macro for a
//     function pointer in one table that loadGlFunctions() (shadelab/gl_loader.h) fills through the
//     current context's getProcAddress. The core links no GL provider (docs/architecture.md). Do not
//     include <GL/gl.h> beside it: glad's header refuses to follow it.
//   - ES 3.0 (WebGL2 on Emscripten): the functions are linked directly from <GLES3/gl3.h>;
//     <webgl/webgl2.h> adds glGetBufferSubData, which WebGL2 has and ES 3.0 does not. The few GL 4.x
//     enums the shared code names are given their values here; the code calls them only where
//     gl_profile.h says they exist (anisotropy comes from EXT_texture_filter_anisotropic, which has
//     the same values).
#pragma once

#include "shadelab/gl_profile.h"

#if SHADELAB_GL_ES3
#include <GLES3/gl3.h>
#include <webgl/webgl2.h>
#ifndef GL_TEXTURE_MAX_ANISOTROPY
#define GL_TEXTURE_MAX_ANISOTROPY 0x84FE
#endif
#ifndef GL_MAX_TEXTURE_MAX_ANISOTROPY
#define GL_MAX_TEXTURE_MAX_ANISOTROPY 0x84FF
#endif
#ifndef GL_PROGRAM_POINT_SIZE
#define GL_PROGRAM_POINT_SIZE 0x8642
#endif
// Framebuffer statuses ES never reports; the shared code names them when it explains a status.
#ifndef GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER
#define GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER 0x8CDB
#endif
#ifndef GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER
#define GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER 0x8CDC
#endif
#else
#include <glad/gl.h>
#endif

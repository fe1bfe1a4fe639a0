// imgui_backend_gl.h — the GL declarations Dear ImGui's OpenGL3 backend is compiled against.
//
// The backend is built with IMGUI_IMPL_OPENGL_LOADER_CUSTOM and this header force-included
// (app/CMakeLists.txt), so it calls the GL entry points that glvnd's libOpenGL exports instead of its
// embedded gl3w loader. (The core reaches GL through its own table, loaded with glfwGetProcAddress:
// docs/architecture.md.) Debian's 1.86 loader
// writes one function pointer past its table (imgui_impl_opengl3_loader.h: 54 names into
// imgl3wProcs.ptr[53]; ocornut/imgui#4830, fixed upstream in 1.87): UndefinedBehaviorSanitizer stops
// the explorer on it before the first frame, and without sanitizers it is a silent overflow.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

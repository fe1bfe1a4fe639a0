// gl_loader.cpp — glad's loader behind loadGlFunctions(), loaded once per provider; on the ES 3.0
// profile (gl_profile.h) the functions are linked directly and only the context's version is checked.
#include "shadelab/gl_loader.h"

#include "shadelab/gl_api.h"

#include <stdexcept>
#include <string_view>

namespace shadelab {
namespace {

// The getProcAddress the table was last filled with. Contexts of one provider share its entry points
// (they are dispatch stubs that follow the current context), so the table is reloaded only when the
// provider changes: makeCurrent() stays cheap.
GlProcLoader loaded_with = nullptr;

std::string glString(GLenum name) {
#if !SHADELAB_GL_ES3
    if (glad_glGetString == nullptr) return "?";
#endif
    const auto* text = reinterpret_cast<const char*>(glGetString(name));
    return text ? text : "?";
}

}  // namespace

void loadGlFunctions(GlProcLoader get_proc_address) {
    if (get_proc_address == nullptr) throw std::invalid_argument("loadGlFunctions: no getProcAddress");
    if (get_proc_address == loaded_with) return;
#if SHADELAB_GL_ES3
    // Linked directly: nothing to load, but the context must be ES 3.0 or later (WebGL2, not WebGL1).
    const std::string version = glString(GL_VERSION);
    if (std::string_view(version).rfind("OpenGL ES 3", 0) != 0) {
        throw std::runtime_error("GL loader: the current context is " + version +
                                 "; shadelab's shaders need OpenGL ES 3.0 (WebGL2, GLSL ES 3.00)");
    }
    loaded_with = get_proc_address;
#else
    loaded_with = nullptr;
    const int version = gladLoadGL(get_proc_address);
    if (version == 0) {
        throw std::runtime_error("GL loader: cannot load the GL functions (no current context, or "
                                 "glGetString(GL_VERSION) failed)");
    }
    const int major = GLAD_VERSION_MAJOR(version);
    const int minor = GLAD_VERSION_MINOR(version);
    if (major < 4 || (major == 4 && minor < 1) || !GLAD_GL_VERSION_4_1) {
        throw std::runtime_error("GL loader: the current context is GL " + std::to_string(major) + "." +
                                 std::to_string(minor) + " (" + glString(GL_VERSION) +
                                 "); shadelab's shaders need GL 4.1 core (GLSL 4.10)");
    }
    // glad marks a version present from GL_VERSION alone; a provider that reports 4.1 but gives no
    // pointer for one of its functions would crash at the first call, so check a few from the top.
    if (glad_glProgramUniformMatrix4dv == nullptr || glad_glGetProgramBinary == nullptr ||
        glad_glDrawElementsInstanced == nullptr || glad_glGenFramebuffers == nullptr) {
        throw std::runtime_error("GL loader: the context reports " + glString(GL_VERSION) +
                                 " but its getProcAddress gives no GL 4.1 entry points");
    }
    loaded_with = get_proc_address;
#endif
}

std::string currentGlRenderer() { return glString(GL_RENDERER); }
std::string currentGlVersion() { return glString(GL_VERSION); }

}  // namespace shadelab

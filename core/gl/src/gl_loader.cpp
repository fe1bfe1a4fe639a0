// gl_loader.cpp — glad's loader behind loadGlFunctions(), loaded once per provider.
#include "shadelab/gl_loader.h"

#include <glad/gl.h>

#include <stdexcept>

namespace shadelab {
namespace {

// The getProcAddress the table was last filled with. Contexts of one provider share its entry points
// (they are dispatch stubs that follow the current context), so the table is reloaded only when the
// provider changes: makeCurrent() stays cheap.
GlProcLoader loaded_with = nullptr;

std::string glString(GLenum name) {
    if (glad_glGetString == nullptr) return "?";
    const auto* text = reinterpret_cast<const char*>(glGetString(name));
    return text ? text : "?";
}

}  // namespace

void loadGlFunctions(GlProcLoader get_proc_address) {
    if (get_proc_address == nullptr) throw std::invalid_argument("loadGlFunctions: no getProcAddress");
    if (get_proc_address == loaded_with) return;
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
}

std::string currentGlRenderer() { return glString(GL_RENDERER); }
std::string currentGlVersion() { return glString(GL_VERSION); }

}  // namespace shadelab

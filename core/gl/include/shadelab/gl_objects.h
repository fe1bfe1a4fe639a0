// gl_objects.h — small move-only RAII wrappers of GL objects (Magnum's GL::Buffer style).
//
// Contract for every type here:
//  * A default-constructed object is empty: id() == 0, and it needs no GL context (it can be created
//    and destroyed anywhere). create()/compile()/link() need a current GL context.
//  * Objects are never copyable; moving transfers the id and leaves the source empty.
//  * release() gives the id up without deleting it (the object becomes empty).
//  * The destructor deletes the GL object, so the context that created it must be current then.
//  * A failed compile or link throws ShaderError and never yields a "valid" object.
#pragma once

#include "shadelab/gl_api.h"
#include "shadelab/texture.h"
#include "shadelab/texture_map.h"

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace shadelab::gl {

// A compile or link failure. what() reads "<stage> shader '<label>': <file>:<line>(<column>): <first
// error>" followed by the whole info log with every "<string>:<line>(<column>)" translated to
// "<file>:<line>(<column>)".
class ShaderError : public std::runtime_error {
public:
    ShaderError(std::string message, std::string stage, std::string file, int line, std::string log)
        : std::runtime_error(std::move(message)),
          stage_(std::move(stage)), file_(std::move(file)), line_(line), log_(std::move(log)) {}
    const std::string& stage() const { return stage_; }  // "vertex", "fragment" or "link"
    const std::string& file() const { return file_; }    // file of the first error ("" if unknown)
    int line() const { return line_; }                   // line of the first error (0 if unknown)
    const std::string& log() const { return log_; }      // the translated info log

private:
    std::string stage_;
    std::string file_;
    int line_;
    std::string log_;
};

// The id-owning core shared by the wrappers. `Deleter` is a function deleting one id of the kind.
template <void (*Deleter)(GLuint)>
class UniqueGlName {
public:
    UniqueGlName() noexcept = default;
    explicit UniqueGlName(GLuint id) noexcept : id_(id) {}
    ~UniqueGlName() { reset(); }
    UniqueGlName(UniqueGlName&& other) noexcept : id_(other.release()) {}
    UniqueGlName& operator=(UniqueGlName&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = other.release();
        }
        return *this;
    }
    UniqueGlName(const UniqueGlName&) = delete;
    UniqueGlName& operator=(const UniqueGlName&) = delete;

    GLuint id() const noexcept { return id_; }
    explicit operator bool() const noexcept { return id_ != 0; }
    GLuint release() noexcept { return std::exchange(id_, 0u); }
    void reset() noexcept {
        if (id_ != 0) Deleter(std::exchange(id_, 0u));
    }

private:
    GLuint id_ = 0;
};

namespace detail {
void deleteBuffer(GLuint id);
void deleteVertexArray(GLuint id);
void deleteShader(GLuint id);
void deleteProgram(GLuint id);
void deleteTexture(GLuint id);
void deleteRenderbuffer(GLuint id);
void deleteFramebuffer(GLuint id);
}  // namespace detail

class Buffer : public UniqueGlName<detail::deleteBuffer> {
public:
    using UniqueGlName::UniqueGlName;
    static Buffer create();
    // Binds to `target` and replaces the whole store (glBufferData).
    void setData(GLenum target, std::span<const std::byte> bytes, GLenum usage);
    // Binds to `target` and overwrites `bytes.size()` bytes at `offset` (glBufferSubData).
    void setSubData(GLenum target, std::size_t offset, std::span<const std::byte> bytes);
};

class VertexArray : public UniqueGlName<detail::deleteVertexArray> {
public:
    using UniqueGlName::UniqueGlName;
    static VertexArray create();
};

enum class ShaderStage { Vertex, Fragment };
const char* toString(ShaderStage stage);  // "vertex" / "fragment"

// One stage's source as it goes to the driver: `text` is the joined source; source string number i
// in its #line directives (and therefore in the driver's info log, as "i:line(column)") stands for
// `file_names[i]`.
struct ShaderSource {
    std::string text;
    std::vector<std::string> file_names;
    std::string label;  // names the program in messages, e.g. "phong/blinn-phong P1 D1"
};

// Rewrites every "<number>:<line>(<column>)" of a Mesa/NVIDIA-style info log into
// "<file>:<line>(<column>)" using `file_names`; unknown numbers are left as they are.
std::string translateInfoLog(const std::string& log, const std::vector<std::string>& file_names);

class Shader : public UniqueGlName<detail::deleteShader> {
public:
    using UniqueGlName::UniqueGlName;
    // Compiles; on failure deletes the object and throws ShaderError naming the stage, file and line.
    static Shader compile(ShaderStage stage, const ShaderSource& source);
};

class Program : public UniqueGlName<detail::deleteProgram> {
public:
    using UniqueGlName::UniqueGlName;
    // Links the stages; `feedback_varyings` (interleaved, captured into one buffer) must be given
    // here because transform feedback is fixed at link time. Throws ShaderError (stage "link").
    static Program link(const Shader& vertex, const Shader& fragment,
                        const std::vector<std::string>& feedback_varyings = {}, const std::string& label = {});
    // The location of a uniform, looked up once after link (-1 when inactive).
    GLint uniformLocation(const char* name) const;
    // Binds the named uniform block to `binding` if the program uses it; returns whether it does.
    bool bindUniformBlock(const char* block_name, GLuint binding) const;
};

// How an uploaded texture is stored on the GPU: both hold the loaded linear values (no sRGB format,
// so the GPU filters exactly what the CPU sampler filters). Float32 is exact; Float16 keeps each value
// to half precision (11 significant bits: a relative error under 2^-10, as a driver may truncate
// rather than round; llvmpipe truncates) for half the memory.
enum class TexelStorage { Float32, Float16 };  // GL_RGBA32F, GL_RGBA16F

// A texture's sampling state, in the names of texture_map.h.
//   wrap: GL_REPEAT, GL_CLAMP_TO_EDGE or GL_MIRRORED_REPEAT on both s and t.
//   filter: Nearest = GL_NEAREST for both, Linear = GL_LINEAR for both (levels above 0 are never
//     sampled), Trilinear = GL_LINEAR_MIPMAP_LINEAR / GL_LINEAR with the mip chain.
//   max_anisotropy: with Trilinear, GL_TEXTURE_MAX_ANISOTROPY = min(this, the driver's maximum)
//     where the driver has anisotropic filtering (maxTextureAnisotropy() > 1); 1 turns it off.
//     Nearest and Linear always use 1, so they stay comparable with the CPU sampler.
struct TextureSampling {
    Wrap wrap = Wrap::Repeat;
    Filter filter = Filter::Trilinear;
    float max_anisotropy = 16.0f;
};

class Texture2D : public UniqueGlName<detail::deleteTexture> {
public:
    using UniqueGlName::UniqueGlName;
    // Storage of `internal_format` (e.g. GL_RGBA32F), nearest filtering, clamped, one level.
    static Texture2D create(GLenum internal_format, int width, int height);
    // A texture holding `image` (texel (i, j) at s = (i + 0.5) / width, t = (j + 0.5) / height, row 0
    // at t = 0, as texture.h orders them) stored as `storage`, with `sampling` applied. Trilinear
    // builds the mip chain with glGenerateMipmap. Throws std::runtime_error, leaving nothing
    // behind, for an image with no texels or the wrong number, one over GL_MAX_TEXTURE_SIZE, or a
    // GL error during the upload (named).
    static Texture2D upload(const TextureImage& image, const TextureSampling& sampling,
                            TexelStorage storage = TexelStorage::Float32);
    // Replaces the sampling state; switching to Trilinear generates the mip chain if the texture has
    // none yet (mipmapped() says whether it has). Both upload() and this bind the texture to the
    // active texture unit and leave that unit with no 2D texture bound: select the unit first.
    void setSampling(const TextureSampling& sampling);
    bool mipmapped() const { return mipmapped_; }

private:
    bool mipmapped_ = false;
};

// The driver's GL_MAX_TEXTURE_MAX_ANISOTROPY where it has anisotropic filtering (GL 4.6,
// GL_ARB_texture_filter_anisotropic or GL_EXT_texture_filter_anisotropic), else 1. Needs a current
// context; asked once per call (cheap, but callers keep the answer).
float maxTextureAnisotropy();

class Renderbuffer : public UniqueGlName<detail::deleteRenderbuffer> {
public:
    using UniqueGlName::UniqueGlName;
    static Renderbuffer create(GLenum internal_format, int width, int height);
};

class Framebuffer : public UniqueGlName<detail::deleteFramebuffer> {
public:
    using UniqueGlName::UniqueGlName;
    static Framebuffer create();
    // Both bind the framebuffer to GL_FRAMEBUFFER first.
    void attach(GLenum attachment, const Texture2D& texture);
    void attach(GLenum attachment, const Renderbuffer& renderbuffer);
    // Throws std::runtime_error naming the status (e.g. GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT).
    void checkComplete() const;
};

// Name of a glGetError code, e.g. "GL_INVALID_OPERATION".
const char* glErrorName(GLenum error);

}  // namespace shadelab::gl

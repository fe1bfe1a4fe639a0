// gl_objects.cpp — the RAII wrappers of gl_objects.h.
#include "shadelab/gl_objects.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string>
#include <string_view>

namespace shadelab::gl {

namespace detail {
void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
void deleteShader(GLuint id) { glDeleteShader(id); }
void deleteProgram(GLuint id) { glDeleteProgram(id); }
void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
void deleteRenderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
}  // namespace detail

namespace {

// glGen* returning 0 means there is no usable context: fail loudly instead of handing out an empty
// object that looks created.
GLuint requireName(GLuint id, const char* what) {
    if (id == 0) throw std::runtime_error(std::string("could not create a GL ") + what + " (is a GL context current?)");
    return id;
}

struct LogPosition {
    std::string file;
    int line = 0;
};

// The first "file:line" of a translated log line that mentions "error".
LogPosition firstErrorPosition(const std::string& translated) {
    std::size_t start = 0;
    std::size_t fallback = std::string::npos;
    while (start < translated.size()) {
        std::size_t end = translated.find('\n', start);
        if (end == std::string::npos) end = translated.size();
        const std::string_view line(translated.data() + start, end - start);
        if (line.find("error") != std::string_view::npos) {
            fallback = start;
            break;
        }
        start = end + 1;
    }
    if (fallback == std::string::npos) return {};
    // "<file>:<line>(<column>): error: ..."
    const std::size_t colon = translated.find(':', fallback);
    const std::size_t paren = translated.find('(', colon == std::string::npos ? fallback : colon);
    if (colon == std::string::npos || paren == std::string::npos) return {};
    const std::string line_text = translated.substr(colon + 1, paren - colon - 1);
    if (line_text.empty() || line_text.find_first_not_of("0123456789") != std::string::npos) return {};
    return {translated.substr(fallback, colon - fallback), std::atoi(line_text.c_str())};
}

std::string firstLineContaining(const std::string& text, std::string_view word) {
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        if (std::string_view(text.data() + start, end - start).find(word) != std::string_view::npos)
            return text.substr(start, end - start);
        start = end + 1;
    }
    const std::size_t end = text.find('\n');
    return text.substr(0, end);
}

// A shader's or program's info log (glGet*InfoLog), without the terminating NUL.
enum class LogOf { Shader, Program };
std::string infoLog(GLuint id, LogOf of) {
    GLint length = 0;
    if (of == LogOf::Shader) glGetShaderiv(id, GL_INFO_LOG_LENGTH, &length);
    else glGetProgramiv(id, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    const auto size = static_cast<GLsizei>(log.size());
    if (of == LogOf::Shader) glGetShaderInfoLog(id, size, nullptr, log.data());
    else glGetProgramInfoLog(id, size, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

}  // namespace

Buffer Buffer::create() {
    GLuint id = 0;
    glGenBuffers(1, &id);
    return Buffer{requireName(id, "buffer")};
}

void Buffer::setData(GLenum target, std::span<const std::byte> bytes, GLenum usage) {
    glBindBuffer(target, id());
    glBufferData(target, static_cast<GLsizeiptr>(bytes.size()), bytes.empty() ? nullptr : bytes.data(), usage);
}

void Buffer::setSubData(GLenum target, std::size_t offset, std::span<const std::byte> bytes) {
    glBindBuffer(target, id());
    glBufferSubData(target, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes.size()), bytes.data());
}

VertexArray VertexArray::create() {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    return VertexArray{requireName(id, "vertex array")};
}

const char* toString(ShaderStage stage) { return stage == ShaderStage::Vertex ? "vertex" : "fragment"; }

std::string translateInfoLog(const std::string& log, const std::vector<std::string>& file_names) {
    // Mesa writes "0:12(5): error: ...", NVIDIA "0(12) : error ..."; both start with the source string
    // number. Only a number at the start of a line, followed by ':' or '(' and then a line number, is
    // rewritten.
    std::string out;
    out.reserve(log.size() + 64);
    std::size_t start = 0;
    while (start < log.size()) {
        std::size_t end = log.find('\n', start);
        if (end == std::string::npos) end = log.size();
        const std::string line = log.substr(start, end - start);
        std::size_t digits = 0;
        while (digits < line.size() && std::isdigit(static_cast<unsigned char>(line[digits]))) ++digits;
        bool rewritten = false;
        if (digits > 0 && digits < line.size() && (line[digits] == ':' || line[digits] == '(') &&
            digits + 1 < line.size() && std::isdigit(static_cast<unsigned char>(line[digits + 1]))) {
            const auto index = static_cast<std::size_t>(std::strtoul(line.substr(0, digits).c_str(), nullptr, 10));
            if (index < file_names.size()) {
                out += file_names[index];
                out += line[digits] == '(' ? std::string(":") + line.substr(digits + 1) : line.substr(digits);
                rewritten = true;
            }
        }
        if (!rewritten) out += line;
        if (end < log.size()) out += '\n';
        start = end + 1;
    }
    return out;
}

Shader Shader::compile(ShaderStage stage, const ShaderSource& source) {
    const GLenum type = stage == ShaderStage::Vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER;
    Shader shader{requireName(glCreateShader(type), "shader")};
    const char* text = source.text.c_str();
    const auto length = static_cast<GLint>(source.text.size());
    glShaderSource(shader.id(), 1, &text, &length);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;

    const std::string translated = translateInfoLog(infoLog(shader.id(), LogOf::Shader), source.file_names);
    const LogPosition where = firstErrorPosition(translated);
    std::string message = std::string(toString(stage)) + " shader '" + source.label + "' failed to compile: " +
                          firstLineContaining(translated, "error") + "\n" + translated;
    // `shader` is deleted as the exception leaves this scope: nothing "valid" survives a failure.
    throw ShaderError(std::move(message), toString(stage), where.file, where.line, translated);
}

Program Program::link(const Shader& vertex, const Shader& fragment, const std::vector<std::string>& feedback_varyings,
                      const std::string& label) {
    Program program{requireName(glCreateProgram(), "program")};
    glAttachShader(program.id(), vertex.id());
    glAttachShader(program.id(), fragment.id());
    if (!feedback_varyings.empty()) {
        std::vector<const char*> names;
        for (const auto& name : feedback_varyings) names.push_back(name.c_str());
        glTransformFeedbackVaryings(program.id(), static_cast<GLsizei>(names.size()), names.data(),
                                    GL_INTERLEAVED_ATTRIBS);
    }
    glLinkProgram(program.id());
    glDetachShader(program.id(), vertex.id());
    glDetachShader(program.id(), fragment.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (ok == GL_TRUE) return program;

    const std::string log = infoLog(program.id(), LogOf::Program);
    std::string message = "program '" + label + "' failed to link: " + firstLineContaining(log, "error") + "\n" + log;
    throw ShaderError(std::move(message), "link", "", 0, log);
}

GLint Program::uniformLocation(const char* name) const { return glGetUniformLocation(id(), name); }

bool Program::bindUniformBlock(const char* block_name, GLuint binding) const {
    const GLuint index = glGetUniformBlockIndex(id(), block_name);
    if (index == GL_INVALID_INDEX) return false;
    glUniformBlockBinding(id(), index, binding);
    return true;
}

Texture2D Texture2D::create(GLenum internal_format, int width, int height) {
    GLuint id = 0;
    glGenTextures(1, &id);
    Texture2D texture{requireName(id, "texture")};
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    // The format/type pair only describes the (absent) initial data; any valid pair will do.
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format), width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    glBindTexture(GL_TEXTURE_2D, 0);
    return texture;
}

namespace {

// GL 4.6 core and both extensions use the same values; the 4.1 loader does not name them.
constexpr GLenum kTextureMaxAnisotropy = 0x84FE;
constexpr GLenum kMaxTextureMaxAnisotropy = 0x84FF;

GLint glWrap(Wrap wrap) {
    switch (wrap) {
        case Wrap::Repeat: return GL_REPEAT;
        case Wrap::Clamp: return GL_CLAMP_TO_EDGE;
        case Wrap::Mirror: return GL_MIRRORED_REPEAT;
    }
    return GL_REPEAT;
}

bool hasAnisotropicFiltering() {
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major > 4 || (major == 4 && minor >= 6)) return true;
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
        if (name == nullptr) continue;
        const std::string_view extension(name);
        if (extension == "GL_ARB_texture_filter_anisotropic" || extension == "GL_EXT_texture_filter_anisotropic") {
            return true;
        }
    }
    return false;
}

}  // namespace

float maxTextureAnisotropy() {
    if (!hasAnisotropicFiltering()) return 1.0f;
    GLfloat maximum = 1.0f;
    glGetFloatv(kMaxTextureMaxAnisotropy, &maximum);
    return maximum >= 1.0f ? maximum : 1.0f;
}

Texture2D Texture2D::upload(const TextureImage& image, const TextureSampling& sampling, TexelStorage storage) {
    if (image.width < 1 || image.height < 1 ||
        image.texels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
        throw std::runtime_error("texture upload: the image is " + std::to_string(image.width) + "x" +
                                 std::to_string(image.height) + " with " + std::to_string(image.texels.size()) +
                                 " texels");
    }
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (image.width > max_size || image.height > max_size) {
        throw std::runtime_error("texture upload: " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                 " is over this driver's GL_MAX_TEXTURE_SIZE of " + std::to_string(max_size));
    }
    GLuint id = 0;
    glGenTextures(1, &id);
    Texture2D texture{requireName(id, "texture")};
    glBindTexture(GL_TEXTURE_2D, texture.id());
    // Rows of RGBA floats are 16-byte multiples, but the state is set anyway: it is shared.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    const GLint internal_format = storage == TexelStorage::Float32 ? GL_RGBA32F : GL_RGBA16F;
    glTexImage2D(GL_TEXTURE_2D, 0, internal_format, image.width, image.height, 0, GL_RGBA, GL_FLOAT,
                 image.texels.data());
    const GLenum error = glGetError();
    glBindTexture(GL_TEXTURE_2D, 0);
    // `texture` is deleted as the exception leaves: a failed upload leaves no texture behind.
    if (error != GL_NO_ERROR) throw std::runtime_error(std::string("texture upload failed: ") + glErrorName(error));
    texture.setSampling(sampling);
    return texture;
}

void Texture2D::setSampling(const TextureSampling& sampling) {
    glBindTexture(GL_TEXTURE_2D, id());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(sampling.wrap));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(sampling.wrap));
    const bool trilinear = sampling.filter == Filter::Trilinear;
    if (trilinear && !mipmapped_) {
        // The chain's levels exist only once generated; until then the texture would be incomplete.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
        glGenerateMipmap(GL_TEXTURE_2D);
        mipmapped_ = true;
    }
    // Nearest and Linear sample level 0 only, whether or not a chain exists.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, mipmapped_ ? 1000 : 0);
    const GLint min_filter = sampling.filter == Filter::Nearest ? GL_NEAREST
                             : trilinear                         ? GL_LINEAR_MIPMAP_LINEAR
                                                                 : GL_LINEAR;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, sampling.filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR);
    const float maximum = maxTextureAnisotropy();
    if (maximum > 1.0f) {
        const float wanted = trilinear ? std::clamp(sampling.max_anisotropy, 1.0f, maximum) : 1.0f;
        glTexParameterf(GL_TEXTURE_2D, kTextureMaxAnisotropy, wanted);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
}

Renderbuffer Renderbuffer::create(GLenum internal_format, int width, int height) {
    GLuint id = 0;
    glGenRenderbuffers(1, &id);
    Renderbuffer renderbuffer{requireName(id, "renderbuffer")};
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer.id());
    glRenderbufferStorage(GL_RENDERBUFFER, internal_format, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    return renderbuffer;
}

Framebuffer Framebuffer::create() {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    return Framebuffer{requireName(id, "framebuffer")};
}

void Framebuffer::attach(GLenum attachment, const Texture2D& texture) {
    glBindFramebuffer(GL_FRAMEBUFFER, id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture.id(), 0);
}

void Framebuffer::attach(GLenum attachment, const Renderbuffer& renderbuffer) {
    glBindFramebuffer(GL_FRAMEBUFFER, id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, renderbuffer.id());
}

void Framebuffer::checkComplete() const {
    glBindFramebuffer(GL_FRAMEBUFFER, id());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE) return;
    const char* name = "unknown status";
    switch (status) {
        case GL_FRAMEBUFFER_UNDEFINED: name = "GL_FRAMEBUFFER_UNDEFINED"; break;
        case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: name = "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT"; break;
        case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: name = "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT"; break;
        case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER: name = "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER"; break;
        case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER: name = "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER"; break;
        case GL_FRAMEBUFFER_UNSUPPORTED: name = "GL_FRAMEBUFFER_UNSUPPORTED"; break;
        case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: name = "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE"; break;
        default: break;
    }
    throw std::runtime_error(std::string("framebuffer incomplete: ") + name);
}

const char* glErrorName(GLenum error) {
    switch (error) {
        case GL_NO_ERROR: return "GL_NO_ERROR";
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        default: return "unknown GL error";
    }
}

}  // namespace shadelab::gl

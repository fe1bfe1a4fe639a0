// read_back.cpp — see read_back.h.
#include "read_back.h"

#include "shadelab/gl_api.h"

#include <algorithm>
#include <cstring>

namespace shadelab::gl {
namespace {

// GL_MESA_pack_invert (every Mesa driver, llvmpipe included): glReadPixels then stores the rows top
// first itself, in the same pass that copies them.
constexpr GLenum kPackInvertMesa = 0x8758;

}  // namespace

bool hasExtension(const char* name) {
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const auto* extension = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
        if (extension != nullptr && std::strcmp(extension, name) == 0) return true;
    }
    return false;
}

// Reads one colour attachment of the bound framebuffer into `image`, in Image's top-row-first order.
// The pixels go straight into the image's own buffer, which is only reallocated when it grows. With
// `pack_invert` the driver writes the rows in that order; otherwise GL's bottom-up rows are swapped in
// place. Either way a frame of an animation or a sweep costs the read and no second copy.
void readAttachment(int index, int width, int height, Image& image, bool pack_invert) {
    image.width = width;
    image.height = height;
    image.pixels.resize(static_cast<std::size_t>(width) * height);
    glReadBuffer(GL_COLOR_ATTACHMENT0 + index);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    if (pack_invert) glPixelStorei(kPackInvertMesa, GL_TRUE);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, image.pixels.data());
    if (pack_invert) {
        glPixelStorei(kPackInvertMesa, GL_FALSE);
        return;
    }
    for (int y = 0; y < height / 2; ++y) {
        const auto top = image.pixels.begin() + static_cast<std::ptrdiff_t>(y) * width;
        const auto bottom = image.pixels.begin() + static_cast<std::ptrdiff_t>(height - 1 - y) * width;
        std::swap_ranges(top, top + width, bottom);
    }
}

Image readAttachment(int index, int width, int height, bool pack_invert) {
    Image image;
    readAttachment(index, width, height, image, pack_invert);
    return image;
}

}  // namespace shadelab::gl

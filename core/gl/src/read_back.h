// read_back.h — reading a render target's pixels back into an Image, and asking for GL extensions.
#pragma once

#include "shadelab/image.h"

namespace shadelab::gl {

// Whether the current context lists the extension `name` (glGetStringi over GL_EXTENSIONS).
bool hasExtension(const char* name);

// Reads colour attachment `index` of the bound framebuffer (RGBA float) into `image`, top row first.
// The image's pixel buffer is reused: nothing is allocated once it holds width x height. With
// `pack_invert` (GL_MESA_pack_invert present) the driver stores the rows top first; otherwise GL's
// bottom-up rows are swapped in place. No second copy either way.
void readAttachment(int index, int width, int height, Image& image, bool pack_invert);
Image readAttachment(int index, int width, int height, bool pack_invert);

}  // namespace shadelab::gl

// gl_api.h — the one include for GL functions and enums: the GL code, the GL tests, and the explorer
//
// The declarations come from the GL 4.1 core loader that glad generates at build time: each gl* name
// is a macro for a function pointer in one table that loadGlFunctions() (shadelab/gl_loader.h) fills
// through the current context's getProcAddress. The core links no GL provider (docs/architecture.md).
// Do not include <GL/gl.h> beside it: glad's header refuses to follow it.
#pragma once

#include <glad/gl.h>

// gl_api.h — the one include for GL functions and enums inside core/src/gl.
//
// The core calls GL 4.1 core entry points directly (prototypes from Mesa's headers) and links no GL
// provider; each executable links libOSMesa or glvnd's libOpenGL (docs/architecture.md).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

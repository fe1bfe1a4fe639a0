// interface.glsl — the constants shared by the shaders and the C++ side, defined once.
// Mirrored by core/gl/include/shadelab/gl_interface.h; test_gl_variants parses this file and checks that
// every #define below has the same name and value there (and the other way round). Only plain
// "#define NAME INTEGER" lines belong here.

// Vertex attribute locations.
#define ATTR_POSITION 0
#define ATTR_NORMAL 1
#define ATTR_FACE_CENTROID 2
#define ATTR_POLYGON_ID 3
#define ATTR_UV 4

// Uniform block binding points (set with glUniformBlockBinding after linking: GLSL 4.10 has no
// layout(binding = N) for blocks).
#define FRAME_BLOCK_BINDING 0
#define MATERIAL_BLOCK_BINDING 1
#define LIGHTS_BLOCK_BINDING 2

// Fragment output locations (the last three only in DEBUG_OUTPUTS variants).
#define OUT_COLOR 0
#define OUT_POSITION 1
#define OUT_NORMAL 2
#define OUT_POLYGON 3
#define OUT_UV 4

// Enabled lights per scene, all kinds together; each per-kind array of the Lights block has this size.
#define MAX_LIGHTS 16

// Texture units of the material's maps (the renderer sets the samplers once per program).
#define TEXTURE_UNIT_DIFFUSE 0
#define TEXTURE_UNIT_SPECULAR 1

// Bumped whenever a uniform block's layout changes (core/gl/src/uniform_blocks.h mirrors the blocks).
#define INTERFACE_VERSION 3

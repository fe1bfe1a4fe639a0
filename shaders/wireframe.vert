// wireframe.vert — the mesh's polygon edges (RenderOptions::wireframe), drawn over the surface.
#include "interface.glsl"

layout(location = ATTR_POSITION) in vec3 a_position;  // object space, the indexed mesh's vertices

// The Frame block's two matrices (uniform_blocks.h packFrame), applied in the same order as
// surface.vert, so a line lands where the surface's own edge is rasterised; locations cached.
uniform mat4 u_clip_from_relative;    // projection * view * translate(eye)
uniform mat4 u_relative_from_object;  // translate(-eye) * model

void main() {
    gl_Position = u_clip_from_relative * (u_relative_from_object * vec4(a_position, 1.0));
}

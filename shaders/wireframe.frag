// wireframe.frag — one constant colour. The surface under the lines was drawn with a polygon offset,
// so an edge on a visible face passes the depth test and an edge behind the surface does not.
#include "interface.glsl"

uniform vec3 u_color;  // location cached after link

layout(location = OUT_COLOR) out vec4 o_color;

void main() {
    o_color = vec4(u_color, 1.0);
}

// marker.frag — one constant colour, cut to a disc.
#include "interface.glsl"

uniform vec3 u_color;  // location cached after link

layout(location = OUT_COLOR) out vec4 o_color;

void main() {
    vec2 from_centre = gl_PointCoord - vec2(0.5);
    if (dot(from_centre, from_centre) > 0.25) discard;
    o_color = vec4(u_color, 1.0);
}

// marker.vert — a light marker: one point sprite at a point or spot light's position.
#include "interface.glsl"

layout(location = ATTR_POSITION) in vec3 a_position;  // camera-relative world position of the light

uniform mat4 u_clip_from_relative;  // projection * view * translate(eye); location cached after link
uniform float u_point_size;         // pixels

void main() {
    gl_Position = u_clip_from_relative * vec4(a_position, 1.0);
    gl_PointSize = u_point_size;
}

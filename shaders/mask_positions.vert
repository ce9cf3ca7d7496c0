#version 450 core
// The editor's mask overlay, pass 1: the world position of the terrain under each pixel, and
// its normal's vertical part for the terrain view's slope shading.
layout(location = 0) in vec3 position_m;
layout(location = 1) in vec3 normal;
uniform mat4 view_projection;
out vec3 world_m;
out vec3 world_normal;
void main() {
  world_m = position_m;
  world_normal = normal;
  gl_Position = view_projection * vec4(position_m, 1.0);
}

#version 450 core
// The editor's mask overlay, pass 1: the world position of the terrain under each pixel.
layout(location = 0) in vec3 position_m;
uniform mat4 view_projection;
out vec3 world_m;
void main() {
  world_m = position_m;
  gl_Position = view_projection * vec4(position_m, 1.0);
}

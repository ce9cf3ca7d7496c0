#version 450 core
#include "common/terrain_shading.glsl"

in vec3 v_world_pos;
in vec3 v_normal;
out vec4 o_color;

void main() { o_color = shade_terrain(v_world_pos, normalize(v_normal)); }

#version 450 core
// The cut-off mask of 2008 §3.5.2: 1 wherever water is the nearest thing on screen. The water
// shader only bends its refraction lookup onto pixels marked here, so objects in front of
// the water never bleed into it.
#include "common/water_mask.glsl"

in vec3 v_world_pos;
in vec3 v_normal;
out float o_water;

void main() {
  if (!painted_here(v_world_pos.xz)) discard;
  o_water = 1.0;
}

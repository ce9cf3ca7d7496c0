#version 450 core
// The caustics splat's light: the still-water area the landed triangle covers per texel of
// the map (the Jacobian of landed -> still, exact on a triangle), added up (blending ONE, ONE).
// Over still water every texel gets 1; where waves focus light, more, where they spread it, less.
in vec2 v_still_texel;
out float o_light;

void main() {
  vec2 dx = dFdx(v_still_texel), dy = dFdy(v_still_texel);
  o_light = abs(dx.x * dy.y - dx.y * dy.x);
}

#version 450 core
// rgb: the world position; alpha: 1 + the normal's y (the cosine of the ground's slope), so
// alpha 0 still marks pixels that show no terrain (the buffer is cleared to 0).
in vec3 world_m;
in vec3 world_normal;
out vec4 position;
void main() { position = vec4(world_m, 1.0 + clamp(normalize(world_normal).y, 0.0, 1.0)); }

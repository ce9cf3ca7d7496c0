#version 450 core
// alpha 1 marks pixels that show terrain (the buffer is cleared to 0).
in vec3 world_m;
out vec4 position;
void main() { position = vec4(world_m, 1.0); }

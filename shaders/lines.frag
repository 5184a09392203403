#version 330 core
// Line pass: solid, or dashed (on for one dash length, off for the next) for ghost outlines.
in vec4 vColor;
in vec2 vDash;
out vec4 fragColor;
void main() {
  if (vDash.y > 0.0 && mod(vDash.x, 2.0 * vDash.y) > vDash.y) discard;
  fragColor = vColor;
}

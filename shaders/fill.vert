#version 330 core
// Fill pass: flat-coloured triangles (rectangle fills, arrow heads, angle wedges, discs).
// Positions arrive in panel pixels, y down; uPanelSize maps them to clip space.
layout(location = 0) in vec2 aPosition;
layout(location = 1) in vec4 aColor;
uniform vec2 uPanelSize;
out vec4 vColor;
void main() {
  vec2 ndc = vec2(aPosition.x / uPanelSize.x * 2.0 - 1.0, 1.0 - aPosition.y / uPanelSize.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
  vColor = aColor;
}

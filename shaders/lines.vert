#version 330 core
// Line pass: thick lines already extruded to triangles on the CPU (stroke_geometry.cpp).
// aDash.x is the distance along the polyline in pixels, aDash.y the dash length (0 = solid).
layout(location = 0) in vec2 aPosition;
layout(location = 1) in vec4 aColor;
layout(location = 2) in vec2 aDash;
uniform vec2 uPanelSize;
out vec4 vColor;
out vec2 vDash;
void main() {
  vec2 ndc = vec2(aPosition.x / uPanelSize.x * 2.0 - 1.0, 1.0 - aPosition.y / uPanelSize.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
  vColor = aColor;
  vDash = aDash;
}

#version 330 core
// Fill pass: the vertex colour, straight alpha (blended src-alpha / one-minus-src-alpha).
in vec4 vColor;
out vec4 fragColor;
void main() { fragColor = vColor; }

#version 330 core
// The image as one quad, placed by the viewer's zoom and pan: uOffset is the quad's centre and
// uScale its half-size, both in normalized device coordinates. No vertex buffer: the four
// corners come from gl_VertexID (a triangle strip).
uniform vec2 uScale;
uniform vec2 uOffset;
out vec2 vUv;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  // Texture row 0 is the image's top row (renderer/io/image.h), drawn at the top of the quad.
  vUv = vec2(corner.x, 1.0 - corner.y);
  gl_Position = vec4(uOffset + (2.0 * corner - 1.0) * uScale, 0.0, 1.0);
}

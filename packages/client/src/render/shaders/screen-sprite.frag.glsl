#version 300 es
precision highp float;
// The sprite's picture, premultiplied alpha (blended ONE, ONE_MINUS_SRC_ALPHA as the book's clients do).
uniform sampler2D uPicture;
in vec2 vUv;
out vec4 outColor;

void main() {
  outColor = texture(uPicture, vUv);
}

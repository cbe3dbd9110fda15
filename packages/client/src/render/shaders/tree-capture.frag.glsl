#version 300 es
precision highp float;
// The picture keeps the material's colour shaded by the sun's direction as the tree billboard's picture
// is (0.45 + 0.55 · n·l, render/impostors/tree-picture.ts); the quad's shader lights it as it lights the
// billboards (billboard-tree.frag.glsl). Alpha 1 where a tree is, 0 (the clear) elsewhere.
uniform vec3 uColour;
uniform vec3 uTowardsSun; // world space
in vec3 vNormal;
out vec4 outColor;

void main() {
  float lambert = max(0.0, dot(normalize(vNormal), uTowardsSun));
  outColor = vec4(uColour * (0.45 + 0.55 * lambert), 1.0);
}

// Chapter 7's vertex hook of the lit scene (lit.vert's <vertex-hooks>, pasted in by the textured lit
// pass): texture coordinates in tiles (the mesh's uvs times the colour map's tile scale) and the view-space
// tangent for normal mapping. A mesh without uvs or tangents (trees, cars) reads them as zero.
layout(location = 6) in vec2 aUv;
layout(location = 7) in vec4 aTangent;
uniform vec2 uUvScale;
#ifdef AFFINE
out vec3 vUvW;
#else
out vec2 vUv;
#endif
out vec4 vViewTangent;
#ifdef DETAIL_NOISE
// The ground's position for its solid texture (book 7.10): its object space is the world's (the ground's
// model matrix is the identity), in metres.
out vec3 vDetailPosition;
#endif
void vertexHook(mat4 modelView) {
#ifdef DETAIL_NOISE
  vDetailPosition = aPosition;
#endif
  vec2 uv = aUv * uUvScale;
#ifdef AFFINE
  // Book 7.4: GLSL ES 3.00 has no `noperspective`; (uv·w, w), both interpolated hyperbolically and
  // divided in the fragment shader, leave uv interpolated linearly on the screen (affine).
  vUvW = vec3(uv * gl_Position.w, gl_Position.w);
#else
  vUv = uv;
#endif
  vViewTangent = vec4(mat3(modelView) * aTangent.xyz, aTangent.w);
}

// The lit scene's vertex shader (book chapter 6): position and normal to view space, the normal by the
// inverse transpose of the model-view matrix (eqs. 6.29–6.30: it stays perpendicular to the surface
// under a non-uniform scale). With GOURAUD the lighting itself is computed here, per vertex, and the
// colour interpolated (6.9 shading techniques).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
#ifdef INSTANCED
layout(location = 2) in mat4 aInstanceMatrix;
#else
uniform mat4 uModelMatrix;
#endif
uniform mat4 uViewMatrix;
uniform mat4 uProjectionMatrix;
out vec3 vViewPosition;
out vec3 vViewNormal;
#ifdef BAKED_LIGHT
// Chapter 11's bake: irradiance, or B/π for the radiosity view.
layout(location = 8) in vec3 aColor;
out vec3 vBaked;
#endif
#ifdef VELOCITY_BUFFER
// Motion blur (book chapter 10, "Motion blur"): where the vertex was on the screen last frame, from the
// last frame's model and view-projection matrices (the book's previous_transform). Instanced, the first
// uPreviousCount copies (a moving item's: the cars) read theirs from uPreviousModels by gl_InstanceID; the
// still scenery's (uPreviousCount 0) is its model matrix.
uniform mat4 uPreviousViewProjection;
#ifdef INSTANCED
uniform mat4 uPreviousModels[MAX_PREVIOUS_MODELS];
uniform int uPreviousCount;
#else
uniform mat4 uPreviousModelMatrix;
#endif
out vec4 vCurrentClip;
out vec4 vPreviousClip;
#endif
#ifndef TEXTURED
void vertexHook(mat4 m) {}
#endif
#ifdef COVERAGE
// The glass panel's picture (exercise 8.6.2 #2) over the mesh's uvs; chapter 7's hooks declare aUv.
#ifndef TEXTURED
layout(location = 6) in vec2 aUv;
#endif
out vec2 vCoverageUv;
#endif
#ifdef GOURAUD
#define VERTEX_LIGHTING
// The material's constants, the block lit.frag.glsl declares (the same members in the same order).
layout(std140) uniform Material {
  vec3 uBaseColor;
  float uOpacity;
  vec3 uEmission;
  float uRoughness;
  float uMetalness;
  float uSpecular;
  float uReflectance;
};
out vec3 vRadiance;
#include <lighting>
#endif
void main() {
#ifdef INSTANCED
  mat4 model = aInstanceMatrix;
#else
  mat4 model = uModelMatrix;
#endif
  mat4 modelView = uViewMatrix * model;
  vec4 viewPosition = modelView * vec4(aPosition, 1.0);
  vViewPosition = viewPosition.xyz;
  vViewNormal = transpose(inverse(mat3(modelView))) * aNormal;
  gl_Position = uProjectionMatrix * viewPosition;
#ifdef BAKED_LIGHT
  vBaked = aColor;
#endif
#ifdef VELOCITY_BUFFER
#ifdef INSTANCED
  mat4 previousModel = gl_InstanceID < uPreviousCount ? uPreviousModels[gl_InstanceID] : model;
#else
  mat4 previousModel = uPreviousModelMatrix;
#endif
  vCurrentClip = gl_Position;
  vPreviousClip = uPreviousViewProjection * previousModel * vec4(aPosition, 1.0);
#endif
  vertexHook(modelView);
#ifdef COVERAGE
  vCoverageUv = aUv;
#endif
#ifdef GOURAUD
  vec3 N = normalize(vViewNormal);
  Surface s = Surface(uBaseColor, uRoughness, uMetalness, uSpecular);
  vRadiance = reflectedRadiance(vViewPosition, N, normalize(-vViewPosition), s, vec2(0.0));
#endif
}

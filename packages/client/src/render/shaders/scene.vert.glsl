// The vertex shader of every pass that draws the scene's meshes (§4.6 "Viewing Transformations":
// model, then view and projection). With INSTANCED the model matrix comes per instance from the view's
// instance buffer (one draw call for every copy of a tree); without, one call per copy sets uModelMatrix.
layout(location = 0) in vec3 aPosition;
#ifdef INSTANCED
layout(location = 2) in mat4 aInstanceMatrix;
#else
uniform mat4 uModelMatrix;
#endif
uniform mat4 uViewProjectionMatrix;
out vec3 vWorldPosition;
#ifdef ALPHA_TEST
// A cut-out caster's uvs (the shadow pass's alpha test, exercise 8.6.2 #2).
layout(location = 6) in vec2 aUv;
out vec2 vUv;
#endif
void main() {
#ifdef INSTANCED
  mat4 model = aInstanceMatrix;
#else
  mat4 model = uModelMatrix;
#endif
  vec4 world = model * vec4(aPosition, 1.0);
  vWorldPosition = world.xyz;
#ifdef ALPHA_TEST
  vUv = aUv;
#endif
  gl_Position = uViewProjectionMatrix * world;
}

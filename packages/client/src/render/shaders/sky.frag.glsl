// The sky's radiance in the view ray's world direction, from its cube map (book 7.7.3, the skybox:
// what it shows depends only on the direction, as if the viewer stood at the cube's centre).
precision highp float;
uniform samplerCube uSky;
// World from view: the transpose of the view matrix's rotation.
uniform mat3 uWorldFromView;
in vec3 vDirection;
out vec4 oColor;
void main() {
  oColor = vec4(texture(uSky, normalize(uWorldFromView * vDirection)).rgb, 1.0);
}

#version 300 es
precision highp float;
// A flare's luminance (the book's luminance textures, drawn here from their shapes) times its tint,
// added to the frame (blending ONE, ONE: black adds nothing, overlapping flares bloom to white).
in vec2 vLocal;
flat in vec3 vColor;
flat in int vKind;
out vec4 outColor;

// The hue of a rainbow ring at t in [0, 1] across its width, red outside.
vec3 spectrum(float t) {
  return clamp(vec3(abs(t * 6.0 - 3.0) - 1.0, 2.0 - abs(t * 6.0 - 2.0), 2.0 - abs(t * 6.0 - 4.0)), 0.0, 1.0);
}

void main() {
  float r = length(vLocal);
  vec3 luminance;
  if (vKind == 0) {
    // Glow: a soft round falloff.
    float g = max(0.0, 1.0 - r);
    luminance = vec3(g * g);
  } else if (vKind == 1) {
    // The sun's glow with its rainbow ring.
    float core = exp(-r * r * 60.0) + 0.15 * max(0.0, 1.0 - r) * max(0.0, 1.0 - r);
    float ringT = (r - 0.62) / 0.22;
    float ring = ringT > 0.0 && ringT < 1.0 ? 0.35 * sin(ringT * 3.14159265) : 0.0;
    luminance = vec3(core) + ring * spectrum(1.0 - ringT);
  } else {
    // Hexagon: flat with a brighter rim, the aperture's shape.
    vec2 p = abs(vLocal);
    float d = max(p.x * 0.8660254 + p.y * 0.5, p.y);
    float inside = clamp((0.9 - d) * 40.0, 0.0, 1.0);
    luminance = vec3(inside * (0.6 + 0.4 * smoothstep(0.7, 0.9, d)));
  }
  outColor = vec4(vColor * luminance, 0.0);
}

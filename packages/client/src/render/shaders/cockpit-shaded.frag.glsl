// The cockpit in a lit frame (chapter 6 on): the fill colour under the light that comes in through the
// windows (uLight, worked out on the CPU from the frame's sky, sun and exposure), shaded by where the
// fragment is, so it reads as a dashboard and pillars rather than a flat cut-out: the dashboard lit
// from above (brightest at its rim, darker towards the driver's knees), the pillars and roof darker
// away from the windshield, and a fine grain of moulded plastic.
precision highp float;
in vec2 vNdc;
uniform vec3 uColor;
uniform float uLight;
// The dashboard's top edge, y = a + b·x² (cockpit-shape.ts `dashboardTop`).
uniform vec2 uDashboard;
out vec4 oColor;

float grain(vec2 p) {
  return fract(sin(dot(floor(p), vec2(12.9898, 78.233))) * 43758.5453);
}

void main() {
  float top = uDashboard.x + uDashboard.y * vNdc.x * vNdc.x;
  float shade;
  if (vNdc.y <= top + 0.002) {
    // The dashboard: 1 at its rim, falling towards the bottom of the screen, a thin highlight on the rim.
    float below = clamp((top - vNdc.y) / (top + 1.0), 0.0, 1.0);
    shade = mix(1.0, 0.45, sqrt(below)) + 0.35 * (1.0 - smoothstep(0.0, 0.02, top - vNdc.y));
  } else {
    // Pillars and roof: lit on their inner face, darker towards the screen's edge and the roof.
    shade = 0.5 + 0.35 * (1.0 - abs(vNdc.x)) - 0.15 * max(vNdc.y, 0.0);
  }
  shade *= 0.96 + 0.08 * grain(gl_FragCoord.xy * 0.5);
  oColor = vec4(uColor * shade * uLight, 1.0);
}

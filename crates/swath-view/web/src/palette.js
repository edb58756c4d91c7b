// Colour ramps shared by the shaders and the legend: t in [0, 1] → colour.
// rainbow: blue (low) → cyan → green → yellow → red (high); grey: dark → white.

export const RAMP_GLSL = /* glsl */ `
vec3 rainbow(float t) {
  float s = clamp(t, 0.0, 1.0) * 4.0;
  if (s < 1.0) return vec3(0.0, s, 1.0);
  if (s < 2.0) return vec3(0.0, 1.0, 2.0 - s);
  if (s < 3.0) return vec3(s - 2.0, 1.0, 0.0);
  return vec3(1.0, 4.0 - s, 0.0);
}
vec3 ramp(float t, int grey) {
  return grey == 1 ? vec3(0.1 + 0.9 * clamp(t, 0.0, 1.0)) : rainbow(t);
}
`;

/** CSS gradient of a palette for the legend bar. */
export function cssGradient(palette) {
  return palette === 'grey'
    ? 'linear-gradient(to right, rgb(26,26,26), rgb(255,255,255))'
    : 'linear-gradient(to right, #0000ff, #00ffff, #00ff00, #ffff00, #ff0000)';
}

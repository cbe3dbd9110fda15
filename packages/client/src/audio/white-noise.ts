/**
 * A buffer of white noise (the tyres' squeal and the impacts filter it), `seconds` long, mono. Made
 * from a fixed linear congruential sequence rather than Math.random: the same sound every time.
 */
export function whiteNoise(context: BaseAudioContext, seconds: number): AudioBuffer {
  const length = Math.max(1, Math.round(context.sampleRate * seconds));
  const buffer = context.createBuffer(1, length, context.sampleRate);
  const samples = buffer.getChannelData(0);
  let state = 0x2545f491;
  for (let i = 0; i < length; i++) {
    // Numerical Recipes' LCG: the top bits are random enough for noise.
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    samples[i] = state / 0x80000000 - 1;
  }
  return buffer;
}

import type { Settings } from '../../settings/settings';

/** The effects `postCompare` can split, each with the frame plan's last pass of it and its targets. */
export const comparedEffects = {
  particles: { lastPass: 'particles', first: 'post-particles', last: 'post-particles' },
  depthOfField: { lastPass: 'depthOfFieldY', first: 'post-depth-of-field-x', last: 'post-depth-of-field-y' },
  blur: { lastPass: 'blurY', first: 'post-blur-x', last: 'post-blur-y' },
  unsharp: { lastPass: 'unsharp', first: 'post-unsharp-x', last: 'post-unsharp' },
  bloom: { lastPass: 'bloom', first: 'post-bloom', last: 'post-bloom' },
} as const;

export type ComparedEffect = keyof typeof comparedEffects;

/**
 * The post chain's pass names with the split screen (`postCompare`) right after the effect it compares,
 * when that effect runs: the steps after it then work on both halves alike. FXAA, on the screen after
 * tone mapping, splits itself (passes/fxaa-pass.ts).
 */
export function withComparison<N extends string>(names: N[], settings: Settings): (N | 'postCompare')[] {
  const compared = settings.postCompare;
  if (compared === 'off' || compared === 'fxaa') return names;
  const at = names.lastIndexOf(comparedEffects[compared].lastPass as N);
  if (at < 0) return names;
  return [...names.slice(0, at + 1), 'postCompare', ...names.slice(at + 1)];
}

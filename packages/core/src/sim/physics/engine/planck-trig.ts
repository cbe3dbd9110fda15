import { atan2 } from '../../../math/arctangent';
import { cos, sin } from '../../../math/trig';

/**
 * planck.js turns angles into rotations with `Math.sin`, `Math.cos` and `Math.atan2` (its `Rot`, its
 * `Sweep` and Body transforms), each read once into a variable of its own module when the module is
 * evaluated (`var math_sin = Math.sin`). Those differ in the last bit between engines (math/trig.ts), so
 * a contact solved in Chromium could leave a car a bit away from where Node leaves it, and a replay
 * saved in the browser would not verify in Node. planck is not edited (node_modules): while its module
 * is evaluated, Math lends it the core's engine-exact functions, and takes its own back right after.
 * Nothing else runs in between in Node (load-eagerly.ts: the imports around planck's); in the browser the
 * loan lasts while the chunk is fetched (load-lazily.ts), and code that calls Math.sin meanwhile gets the
 * core's, within 1 ulp of the native one.
 */

const native = { sin: Math.sin, cos: Math.cos, atan2: Math.atan2 };
let loans = 0;

/** Math.sin, Math.cos and Math.atan2 become the core's until `takeTrigBack`. */
export function lendTrig(): void {
  if (loans++ > 0) return;
  Math.sin = sin;
  Math.cos = cos;
  Math.atan2 = atan2;
}

/** Math's own functions again (once every loan is back). */
export function takeTrigBack(): void {
  if (loans === 0 || --loans > 0) return;
  Math.sin = native.sin;
  Math.cos = native.cos;
  Math.atan2 = native.atan2;
}

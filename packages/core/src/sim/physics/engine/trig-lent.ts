// Imported just before planck.js (load-eagerly.ts): its module reads Math's functions as it is evaluated.
import { lendTrig } from './planck-trig';

lendTrig();

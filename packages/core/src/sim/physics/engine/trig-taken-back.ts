// Imported just after planck.js (load-eagerly.ts): it has read Math's functions by now.
import { takeTrigBack } from './planck-trig';

takeTrigBack();

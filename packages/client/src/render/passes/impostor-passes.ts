// Chapter 9's passes, one chunk loaded by render/frame-plan.ts the first time a frame needs one of them.
export { BillboardTreePass } from './billboard-tree-pass';
export { CarImpostorPass } from './car-impostor-pass';
export { CloudTreePass } from './cloud-tree-pass';
export { LensFlarePass } from './lens-flare-pass';
export { SpeedometerPass } from './speedometer-pass';
export { TreeGroupPass } from './tree-group-pass';

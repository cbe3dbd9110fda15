// @nvmc/scene: geometry shared by the client and the ray tracer. Pure TypeScript: no DOM, no GL.

export * from './bounds';
export * from './brdf';
export * from './lights';
export * from './materials';
export * from './mesh';
export * from './mesh-builder';
export * from './model/car-model';
export * from './model/model';
export * from './normals';
export * from './polygon/ear-clipping';
export * from './primitives/cone';
export * from './primitives/cube';
export * from './primitives/cylinder';
export * from './primitives/quad';
export * from './primitives/sphere';
export * from './race/buildings';
export * from './race/car';
export * from './race/curbs';
export * from './race/ground';
export * from './race/instances';
export * from './race/lamps';
export * from './race/race-meshes';
export * from './race/track';
export * from './race/trees';
export * from './race/tunnels';
export * from './tangents';

// @nvmc/scene/readers: files into models (glTF 2.0 with gltf-transform, OBJ with loaders.gl). Apart from
// the package's index so that a bundle which never reads a file never carries the readers.

export * from './gltf/read-gltf';
export * from './obj/read-obj';

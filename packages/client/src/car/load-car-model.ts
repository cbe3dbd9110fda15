import { defaultArcadeSpec } from '@nvmc/core';
import { type CarModel, carModelFromModel, type Model, unpackCarModel } from '@nvmc/scene';

/**
 * Fetches a car model (glTF 2.0: .glb or .gltf; Wavefront OBJ: .obj with the .mtl its `mtllib` names)
 * (a `data:` address says which by its type, `model/obj`, `model/gltf-binary` or `model/gltf+json`)
 * and fits it into the physics car's box (`carModelFromModel`). The readers (gltf-transform,
 * loaders.gl) come in their own chunk, fetched with the first model, so the page's start stays small.
 * A failure is an error naming the address and what went wrong (`car: cars/x.glb: HTTP 404`).
 */
export async function loadCarModel(url: string, baseUrl: string): Promise<CarModel> {
  const address = new URL(url, baseUrl).href;
  const readers = await import('@nvmc/scene/readers');
  const bytes = await fetchBytes(url, address);
  let model: Model;
  try {
    if (/\.obj$/i.test(new URL(address).pathname) || /^data:model\/obj[;,]/i.test(address)) {
      const text = new TextDecoder().decode(bytes);
      const library = /^mtllib\s+(.+?)\s*$/m.exec(text)?.[1];
      const mtl = library
        ? new TextDecoder().decode(await fetchBytes(library, new URL(library, address).href))
        : undefined;
      model = readers.readObj(text, url, mtl);
    } else if (!readers.isGlb(bytes) && /\.gltf$/i.test(new URL(address).pathname)) {
      // A .gltf may keep its buffers in files beside it: gltf-transform fetches them from its address.
      try {
        model = readers.modelFromDocument(await readers.gltfIO().read(address), url);
      } catch (error) {
        const message = (error as Error).message;
        throw new Error(
          message.startsWith('model: ') ? message : `model: ${url}: not a glTF 2.0 file: ${message}`,
        );
      }
    } else model = await readers.readGltf(bytes, url);
    return carModelFromModel(model, defaultArcadeSpec);
  } catch (error) {
    throw new Error(`car: ${(error as Error).message}`);
  }
}

/**
 * Fetches a car pack (`packCarModel`: a model already read and fitted, the built-in car's form) and
 * reads it without the glTF readers, so the first frame does not wait for their chunk.
 */
export async function loadCarPack(url: string, baseUrl: string): Promise<CarModel> {
  const bytes = await fetchBytes(url, new URL(url, baseUrl).href);
  return unpackCarModel(bytes, url);
}

async function fetchBytes(name: string, address: string): Promise<Uint8Array> {
  let response: Response;
  try {
    response = await fetch(address);
  } catch (error) {
    throw new Error(`car: ${name}: ${(error as Error).message}`);
  }
  if (!response.ok) throw new Error(`car: ${name}: HTTP ${response.status}`);
  return new Uint8Array(await response.arrayBuffer());
}

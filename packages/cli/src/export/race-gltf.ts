import { Document, type Material as GltfMaterial, type Node as GltfNode } from '@gltf-transform/core';
import { KHRLightsPunctual, KHRMaterialsEmissiveStrength } from '@gltf-transform/extensions';
import type { Race } from '@nvmc/core';
import {
  type AreaLight,
  type CarModel,
  type DirectionalLight,
  type Mesh,
  type PointLight,
  raceLights,
  raceMaterials,
  type Material as SceneMaterial,
} from '@nvmc/scene';
import { areaLightMesh, placedCarPieces, raceCameras, raceLighting, raceParts } from '@nvmc/trace';
import { mat4, quat, vec3 } from 'gl-matrix';

/**
 * `nvmc export --race FILE --to gltf`: the race scene the tracer renders, as a glTF 2.0 document —
 * every part of `@nvmc/scene` (the same meshes the game draws, instances expanded) with its shared
 * material as PBR metallic-roughness, the tunnels' area lights as emissive rectangles, the car on the
 * start line, the sun and the lamps as KHR_lights_punctual and the book's four cameras. Light values
 * are the tracer's (`raceLighting`), so `nvmc render --scene` of the file lights it as `--race` does;
 * the sky is not in glTF and is left out.
 */
export function raceDocument(race: Race, carModel?: CarModel): Document {
  const document = new Document();
  const buffer = document.createBuffer();
  const lights = document.createExtension(KHRLightsPunctual);
  const strength = document.createExtension(KHRMaterialsEmissiveStrength);
  const scene = document.createScene(race.name || 'race');
  document.getRoot().setDefaultScene(scene);

  const materials = new Map<string, GltfMaterial>();
  const material = (m: SceneMaterial, emissionScale: number): GltfMaterial => {
    const existing = materials.get(m.name);
    if (existing) return existing;
    const [r, g, b] = m.baseColor;
    const gltf = document
      .createMaterial(m.name)
      .setBaseColorFactor([r, g, b, m.alphaMode === 'blend' ? 0.35 : 1])
      .setMetallicFactor(m.metalness)
      .setRoughnessFactor(m.roughness)
      .setAlphaMode(m.alphaMode === 'blend' ? 'BLEND' : m.alphaMode === 'mask' ? 'MASK' : 'OPAQUE');
    const emission = m.emission.map((c) => c * emissionScale);
    const peak = Math.max(...emission);
    if (peak > 0) {
      // glTF's emissive factor stops at 1: the rest goes into KHR_materials_emissive_strength.
      gltf.setEmissiveFactor(emission.map((c) => c / Math.max(1, peak)) as [number, number, number]);
      if (peak > 1)
        gltf.setExtension(
          'KHR_materials_emissive_strength',
          strength.createEmissiveStrength().setEmissiveStrength(peak),
        );
    }
    materials.set(m.name, gltf);
    return gltf;
  };
  const addMesh = (name: string, mesh: Mesh, m: GltfMaterial) => {
    const primitive = document
      .createPrimitive()
      .setMaterial(m)
      .setAttribute(
        'POSITION',
        document.createAccessor(`${name}.position`, buffer).setType('VEC3').setArray(mesh.positions),
      )
      .setIndices(
        document
          .createAccessor(`${name}.index`, buffer)
          .setType('SCALAR')
          .setArray(Uint32Array.from(mesh.indices)),
      );
    if (mesh.normals)
      primitive.setAttribute(
        'NORMAL',
        document.createAccessor(`${name}.normal`, buffer).setType('VEC3').setArray(mesh.normals),
      );
    scene.addChild(document.createNode(name).setMesh(document.createMesh(name).addPrimitive(primitive)));
  };

  const byPart = new Map(Object.values(raceMaterials(race)).map((m) => [m.name, m]));
  raceParts(race).forEach((part, i) => {
    const m = byPart.get(part.name);
    if (!m) throw new Error(`export: race part "${part.name}" has no material in @nvmc/scene`);
    addMesh(`${part.name} ${i}`, part.mesh, material(m, raceLighting.emissionRadiance));
  });
  const shared = raceLights(race);
  for (const light of shared.filter((l): l is AreaLight => l.kind === 'area')) {
    const [r, g, b] = light.color;
    const look: SceneMaterial = {
      name: light.name,
      baseColor: [0.8, 0.8, 0.8],
      roughness: 1,
      metalness: 0,
      specular: 0.5,
      emission: [r, g, b].map((c) => c * light.intensity) as [number, number, number],
      textures: {},
      alphaMode: 'opaque',
    };
    addMesh(light.name, areaLightMesh(light), material(look, raceLighting.areaLightRadiance));
  }
  if (carModel)
    placedCarPieces(race, carModel).forEach((piece, i) => {
      addMesh(
        `car.${piece.material.name} ${i}`,
        piece.mesh,
        material({ ...piece.material, name: `car.${piece.material.name}` }, 1),
      );
    });

  const lightNode = (name: string, node: GltfNode) => scene.addChild(node.setName(name));
  for (const sun of shared.filter((l): l is DirectionalLight => l.kind === 'directional')) {
    const [x, y, z] = sun.direction;
    // A directional light shines along its node's −z; the shared direction points at the sun.
    const shining = vec3.normalize(vec3.create(), [-x, -y, -z]);
    const light = lights
      .createLight(sun.name)
      .setType('directional')
      .setColor([...sun.color])
      .setIntensity(sun.intensity * raceLighting.sunIrradiance);
    lightNode(
      sun.name,
      document
        .createNode()
        .setRotation([...quat.rotationTo(quat.create(), [0, 0, -1], shining)] as [
          number,
          number,
          number,
          number,
        ])
        .setExtension('KHR_lights_punctual', light),
    );
  }
  for (const lamp of shared.filter((l): l is PointLight => l.kind === 'point')) {
    const light = lights
      .createLight(lamp.name)
      .setType('point')
      .setColor([...lamp.color])
      .setIntensity(lamp.intensity * raceLighting.lampIntensity);
    lightNode(
      lamp.name,
      document
        .createNode()
        .setTranslation([...lamp.position])
        .setExtension('KHR_lights_punctual', light),
    );
  }
  for (const pose of raceCameras(race)) {
    // targetTo: the frame at the eye whose −z looks at the target, y up: a glTF camera's node.
    const frame = mat4.targetTo(mat4.create(), pose.eye, pose.target, pose.up);
    const camera = document
      .createCamera(pose.name)
      .setType('perspective')
      .setYFov(pose.fovY)
      .setAspectRatio(16 / 9)
      .setZNear(0.1);
    scene.addChild(
      document
        .createNode(`${pose.name} camera`)
        .setTranslation([...pose.eye])
        .setRotation([...mat4.getRotation(quat.create(), frame)] as [number, number, number, number])
        .setCamera(camera),
    );
  }
  return document;
}

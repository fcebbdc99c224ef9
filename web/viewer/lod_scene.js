// A GLB from `boundlod lod` as per-part LOD switches (docs/lod.md "GLB layout"): each part is a
// scene root node `<part>_lod0` whose MSFT_lod.ids name the coarser levels' nodes (kept out of
// the scene by MSFT_lod), and every level's node carries `extras` with its guaranteed bound and
// triangle count, and the part's bounding sphere. The switch itself is lod_select.js.
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";

import { matrixStretch, selectLevel } from "./lod_select.js";

// One colour per level for the wireframe mode (the paper's lion: each part coloured by the level
// it is drawing). Level 0 (the input) white, then hues far enough apart to tell neighbours apart.
export const kLevelColours = ["#ffffff", "#4fc3f7", "#81c784", "#fff176", "#ffb74d", "#e57373", "#ba68c8",
                              "#f06292", "#a1887f", "#4db6ac", "#7986cb", "#dce775"];
export const levelColour = (i) => kLevelColours[Math.min(i, kLevelColours.length - 1)];

function triangleCount(object) {
  let n = 0;
  object.traverse((o) => {
    if (!o.isMesh) return;
    const g = o.geometry;
    n += (g.index ? g.index.count : g.attributes.position.count) / 3;
  });
  return n;
}

// The part's levels from its nodes' extras; a GLB without them (any other file) gives one level
// per node (coarser ones never chosen) and a bounding sphere computed here, so the page still
// shows it.
function partFromObjects(name, objects) {
  const levels = objects.map((object, i) => {
    const x = object.userData ?? {};
    return {
      index: Number.isInteger(x.boundlod_level) ? x.boundlod_level : i,
      triangles: Number.isFinite(x.triangles) ? x.triangles : triangleCount(object),
      // Without a bound a coarser level is never known to be good enough: Infinity keeps it off.
      bound: Number.isFinite(x.bound) ? x.bound : i === 0 ? 0 : Infinity,
      // The bound over the part's bounding-box diagonal, as `lod` reports it (null when unknown).
      boundRelative: Number.isFinite(x.bound_relative) ? x.bound_relative : i === 0 ? 0 : null,
      // The part has vanished onto the other parts (`lod` on a scene): a node without a mesh, drawn
      // as nothing, its bound holding whatever levels the other parts show.
      vanished: x.vanished === true,
      object,
    };
  });
  const x0 = objects[0].userData ?? {};
  let center, radius;
  if (Array.isArray(x0.sphere_center) && Number.isFinite(x0.sphere_radius)) {
    center = new THREE.Vector3().fromArray(x0.sphere_center);
    radius = x0.sphere_radius;
  } else {
    const box = new THREE.Box3().setFromObject(objects[0]);
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    // setFromObject is in world space; with no parent yet that is the node's own frame times its
    // matrix, so undo the matrix to keep `center` in the node's coordinates like the extras.
    center = sphere.center.applyMatrix4(objects[0].matrix.clone().invert());
    radius = sphere.radius;
  }
  return { name, levels, center, radius, hasBounds: Number.isFinite(x0.bound) };
}

// A GLB's bytes (from a URL or a dropped file) as parts. GLTFLoader builds only the scene's
// nodes; the coarser levels (outside the scene, as MSFT_lod requires) come from getDependency.
export async function partsFromGlb(buffer) {
  const magic = new Uint8Array(buffer, 0, Math.min(4, buffer.byteLength));
  if (String.fromCharCode(...magic) !== "glTF")
    throw new Error("not a GLB (no 'glTF' magic at byte 0; `boundlod lod IN -o OUT.glb` makes one)");
  const gltf = await new GLTFLoader().parseAsync(buffer, "");
  const { parser } = gltf;
  const json = parser.json;
  const roots = json.scenes?.[json.scene ?? 0]?.nodes ?? [];
  const parts = [];
  for (const nodeIndex of roots) {
    const def = json.nodes[nodeIndex];
    const ids = def.extensions?.MSFT_lod?.ids ?? [];
    const objects = await Promise.all([nodeIndex, ...ids].map((i) => parser.getDependency("node", i)));
    for (const o of objects) o.removeFromParent();
    const name = (def.name ?? `part${parts.length}`).replace(/_lod0$/, "");
    parts.push(partFromObjects(name, objects));
  }
  return parts;
}

// Frees the GPU copies of a model that is no longer shown (geometry, materials, textures).
export function disposeParts(parts) {
  for (const part of parts)
    for (const level of part.levels)
      level.object.traverse((o) => {
        if (!o.isMesh) return;
        o.geometry.dispose();
        const material = solidMaterials.get(o) ?? o.material;
        for (const value of Object.values(material)) if (value?.isTexture) value.dispose();
        material.dispose();
      });
}

// The box around every part's input (level 0) in the scene's coordinates, for framing the view.
export function sceneBox(parts) {
  const box = new THREE.Box3();
  for (const p of parts) box.union(new THREE.Box3().setFromObject(p.levels[0].object));
  return box;
}

// The union of the parts' spheres (centre of the boxes around them; radius that holds them all).
export function sceneSphere(parts) {
  const box = new THREE.Box3();
  for (const p of parts) {
    const c = p.center.clone().applyMatrix4(p.levels[0].object.matrix);
    box.expandByPoint(c.clone().addScalar(p.radius)).expandByPoint(c.clone().addScalar(-p.radius));
  }
  const center = box.getCenter(new THREE.Vector3());
  let radius = 0;
  for (const p of parts) {
    const c = p.center.clone().applyMatrix4(p.levels[0].object.matrix);
    radius = Math.max(radius, c.distanceTo(center) + p.radius);
  }
  return { center, radius: radius || 1 };
}

// One copy of the whole model: per part a group holding every level (only the chosen one
// visible). Copy 0 uses the loaded objects, the others clones sharing geometry and materials.
export function buildInstance(parts, copy) {
  const root = new THREE.Group();
  const switches = parts.map((part) => {
    const group = new THREE.Group();
    const meshes = part.levels.map((level) => {
      const object = copy === 0 ? level.object : level.object.clone();
      object.visible = false;
      group.add(object);
      return object;
    });
    root.add(group);
    return { part, meshes, current: -1 };
  });
  return { root, switches };
}

// Per part of an instance, the triangles of the meshes visible now (the scene graph itself, not
// the files' counts): what the browser tests check a vanished level against.
export function visibleTriangles(instance) {
  return instance.switches.map((sw) => {
    let n = 0;
    sw.meshes.forEach((object) => object.visible && (n += triangleCount(object)));
    return n;
  });
}

const scratch = new THREE.Sphere();

// Chooses and shows each part's level in one instance for this camera. Returns the triangles
// drawn, and those of parts whose bounding sphere meets the view frustum (what is not culled).
export function updateInstance(instance, camera, frustum, heightPixels, pixels) {
  const count = { triangles: 0, inView: 0 };
  for (const sw of instance.switches) {
    const node = sw.meshes[0];
    scratch.set(scratch.center.copy(sw.part.center).applyMatrix4(node.matrixWorld),
                sw.part.radius * matrixStretch(node.matrixWorld.elements));
    const view = {
      distance: camera.position.distanceTo(scratch.center),
      radius: scratch.radius,
      heightPixels,
      fovDegrees: camera.fov,
      pixels,
    };
    const level = selectLevel(sw.part.levels, view);
    if (level !== sw.current) {
      sw.meshes.forEach((m, i) => (m.visible = i === level));
      sw.current = level;
    }
    sw.distance = view.distance;
    sw.radius = view.radius;
    count.triangles += sw.part.levels[level].triangles;
    if (frustum.intersectsSphere(scratch)) count.inView += sw.part.levels[level].triangles;
  }
  return count;
}

// How the parts are drawn: "solid" (the file's materials, lit by the environment), "wire" (one
// unlit colour per level, shared by every part: lit materials on lines without normals render
// black) or "mask" (flat white, for the silhouette test). Unlit colours are not tone mapped, so
// the wireframe shows the legend's colours exactly. The solid material is kept in a WeakMap, not
// userData: clone() deep-copies userData through JSON.
const wireMaterials = new Map();
const solidMaterials = new WeakMap();
let maskMaterial = null;
function wireMaterial(level) {
  if (!wireMaterials.has(level))
    wireMaterials.set(level, new THREE.MeshBasicMaterial({ color: levelColour(level), wireframe: true, toneMapped: false }));
  return wireMaterials.get(level);
}

export function setLook(instance, look) {
  maskMaterial ??= new THREE.MeshBasicMaterial({ color: 0xffffff, toneMapped: false });
  for (const sw of instance.switches) {
    sw.meshes.forEach((object, level) =>
      object.traverse((o) => {
        if (!o.isMesh) return;
        if (!solidMaterials.has(o)) solidMaterials.set(o, o.material);
        o.material = look === "wire" ? wireMaterial(level) : look === "mask" ? maskMaterial : solidMaterials.get(o);
      }),
    );
  }
}

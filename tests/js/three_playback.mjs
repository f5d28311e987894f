// Loads the fixture's files with three.js's GLTFLoader under Node and plays the animation through three's own
// AnimationMixer (LINEAR keyframe interpolation) and Mesh.getVertexPosition (CPU morph targets); the morphed
// positions must match the engine's LocalizedBlend (the fixture's <name>.expected.*) to 1e-5 of the head size.
//   node three_playback.mjs DIR NAME
import fs from 'node:fs';
import path from 'node:path';
import {fileURLToPath, pathToFileURL} from 'node:url';
import * as THREE from 'three';
import {GLTFLoader} from 'three/addons/loaders/GLTFLoader.js';

import {readExpected} from './check_support.mjs';

// What Node lacks for GLTFLoader: fetch() of file: URLs (a .gltf's .bin beside it), and the ProgressEvent that
// three's FileLoader reports its progress with.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) {
    super(type);
    Object.assign(this, init);
  }
};
const nodeFetch = globalThis.fetch;
globalThis.fetch = async (input, init) => {
  const url = typeof input === 'string' ? input : input.url;
  if (url.startsWith('file:')) return new Response(await fs.promises.readFile(fileURLToPath(url)));
  return nodeFetch(input, init);
};

const [dir, name] = process.argv.slice(2);
const expected = readExpected(dir, name);
const tolerance = 1e-5 * expected.head_size_m;

function load(file) {
  const bytes = fs.readFileSync(path.join(dir, file));
  const data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) =>
    new GLTFLoader().parse(data, pathToFileURL(dir).href + '/', resolve, reject));
}

let failures = 0;
for (const file of expected.files) {
  const gltf = await load(file);
  let mesh = null;
  gltf.scene.traverse((o) => { if (o.isMesh && o.morphTargetInfluences) mesh = o; });
  if (!mesh) throw new Error(`${file}: no mesh with morph targets`);
  const names = Object.entries(mesh.morphTargetDictionary).sort((a, b) => a[1] - b[1]).map((e) => e[0]);
  if (JSON.stringify(names) !== JSON.stringify(expected.target_names))
    throw new Error(`${file}: morph target names differ from the engine's: ${names.slice(0, 5)}...`);
  const count = mesh.geometry.attributes.position.count;
  if (count !== expected.vertices) throw new Error(`${file}: ${count} vertices, expected ${expected.vertices}`);
  if (gltf.animations.length !== 1) throw new Error(`${file}: ${gltf.animations.length} animations, expected 1`);
  const clip = gltf.animations[0];
  const times = clip.tracks[0].times;
  if (times.length !== expected.frames) throw new Error(`${file}: ${times.length} keys, expected ${expected.frames}`);

  const mixer = new THREE.AnimationMixer(gltf.scene);
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce);
  action.clampWhenFinished = true;
  action.play();
  const p = new THREE.Vector3(), rest = new THREE.Vector3();
  const base = mesh.geometry.attributes.position;
  expected.samples.forEach(({frame, mix}, s) => {
    const next = Math.min(frame + 1, times.length - 1);
    const t = (1 - mix) * times[frame] + mix * times[next];
    mixer.setTime(t);
    let worst = 0, moved = 0;
    for (let g = 0; g < count; ++g) {
      mesh.getVertexPosition(g, p);
      rest.fromBufferAttribute(base, g);
      const o = (s * count + g) * 3;
      const e = expected.positions;
      worst = Math.max(worst, Math.abs(p.x - e[o]), Math.abs(p.y - e[o + 1]), Math.abs(p.z - e[o + 2]));
      moved = Math.max(moved, p.distanceTo(rest));
    }
    const ok = worst <= tolerance;
    if (!ok) ++failures;
    console.log(`${file}: frame ${frame}${mix ? ` + ${mix}` : ''} (t = ${t.toFixed(6)} s): max |three - engine| = ` +
                `${worst.toExponential(3)} m = ${(worst / expected.head_size_m).toExponential(3)} head sizes ` +
                `(largest morph ${moved.toExponential(3)} m) ${ok ? 'ok' : 'FAILED'}`);
  });
}
if (failures > 0) {
  console.error(`FAILED: ${failures} samples beyond 1e-5 of the head size (${tolerance.toExponential(3)} m)`);
  process.exit(1);
}
console.log(`OK: ${expected.files.length} files, ${expected.samples.length} samples each, within 1e-5 head sizes`);

// Is a controller within reach of the scissors? Distance from a point to the tool's parts.
//
// The parts are boxes in the tool's own frame (origin P0, +z nz, -x back along the tool to the
// handle; annotator/assets/make_scissor_mesh.py): one per mesh of the scissor model once it has
// loaded, plus the cutting-plane disc. A point inside a part is at distance 0, so a hand closed
// round the handle or the hydraulic body holds the tool, as the experts held the real one.
import * as THREE from 'three';

export const GRAB_REACH = 0.04; // m (world): a grip this close to a part of the tool grabs it

// Until the model has loaded: the tool's whole length, P0 back to the handle's end (0.445 m).
const FALLBACK = [new THREE.Box3(new THREE.Vector3(-0.445, -0.03, -0.03), new THREE.Vector3(0.06, 0.03, 0.03))];

export class ToolReach {
  constructor(tool, discRadius) {
    this.tool = tool; // the THREE.Object3D whose frame is the tool frame
    this.disc = new THREE.Box3(new THREE.Vector3(-discRadius, -discRadius, -0.004), new THREE.Vector3(discRadius, discRadius, 0.004));
    this.parts = FALLBACK;
    this._inv = new THREE.Matrix4();
    this._q = new THREE.Vector3();
    this._s = new THREE.Vector3();
  }

  /** Take the parts from the loaded model (an Object3D already added under the tool). */
  setModel(model) {
    this.tool.updateMatrixWorld(true);
    const inv = this.tool.matrixWorld.clone().invert();
    const parts = [];
    model.traverse((o) => {
      if (!o.isMesh) return;
      o.geometry.computeBoundingBox();
      parts.push(o.geometry.boundingBox.clone().applyMatrix4(inv.clone().multiply(o.matrixWorld)));
    });
    if (parts.length) this.parts = parts;
  }

  /** World distance (m) from the world point ``p`` to the nearest part (0 inside one). */
  distance(p) {
    const m = this.tool.matrixWorld;
    this._inv.copy(m).invert();
    const q = this._q.copy(p).applyMatrix4(this._inv);
    let d = this.disc.distanceToPoint(q);
    for (const b of this.parts) d = Math.min(d, b.distanceToPoint(q));
    return d * this._s.setFromMatrixScale(m).x; // the tool frame carries the world's scale
  }
}

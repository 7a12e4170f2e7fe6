// The frame's ROIs in the cloud (camera frame, m): a ring and a name tag at each ROI's centre,
// the selected one bright, and the planes already placed on the other ROIs, faint, so the
// labeler sees which ear the scissors are on and what is done.
import * as THREE from 'three';
import { PALETTE } from './palette.js';

const RING_RADIUS = 0.012; // m

/** A circle of ``radius`` (m) in the xy plane as a line loop: the edge that shows a disc
 * through the points around it. */
export function circleOutline(radius, color, { depthTest = true, opacity = 1.0 } = {}) {
  const pts = Array.from({ length: 64 }, (_, i) => {
    const a = (2 * Math.PI * i) / 64;
    return new THREE.Vector3(radius * Math.cos(a), radius * Math.sin(a), 0);
  });
  const line = new THREE.LineLoop(
    new THREE.BufferGeometry().setFromPoints(pts),
    new THREE.LineBasicMaterial({ color, depthTest, transparent: opacity < 1, opacity }),
  );
  line.renderOrder = depthTest ? 0 : 2;
  return line;
}

function tag(text, color) {
  const c = document.createElement('canvas');
  c.width = 256;
  c.height = 64;
  const g = c.getContext('2d');
  g.fillStyle = 'rgba(15,18,22,0.75)';
  g.fillRect(0, 0, c.width, c.height);
  g.font = '34px sans-serif';
  g.fillStyle = color;
  g.fillText(text, 12, 44);
  const tex = new THREE.CanvasTexture(c);
  tex.colorSpace = THREE.SRGBColorSpace;
  const s = new THREE.Sprite(new THREE.SpriteMaterial({ map: tex, depthTest: false, transparent: true }));
  s.scale.set(0.06, 0.015, 1);
  s.renderOrder = 2;
  return s;
}

function hex(c) {
  return `#${c.toString(16).padStart(6, '0')}`;
}

export class RoiMarkers {
  constructor(parent) {
    this.group = new THREE.Group();
    parent.add(this.group);
    this.key = '';
  }

  /** Redraw for ``state`` (the server's); a no-op while nothing they show has changed. */
  update(state) {
    const rois = state ? state.rois : [];
    const key = JSON.stringify([state && state.frame_id, state && state.selected, rois.map((r) => [r.roi_id, r.status, r.p0, r.nz])]);
    if (key === this.key) return false;
    this.key = key;
    for (const o of [...this.group.children]) {
      this.group.remove(o);
      o.traverse((x) => { if (x.geometry) x.geometry.dispose(); if (x.material) { if (x.material.map) x.material.map.dispose(); x.material.dispose(); } });
    }
    rois.forEach((r, i) => {
      const selected = r.roi_id === state.selected;
      const color = selected ? PALETTE.selected : r.status ? PALETTE.decided : PALETTE.roi;
      const at = new THREE.Vector3(...r.center);
      const ring = new THREE.Mesh(
        new THREE.TorusGeometry(RING_RADIUS, selected ? 0.0018 : 0.001, 8, 32),
        new THREE.MeshBasicMaterial({ color, transparent: true, opacity: selected ? 1.0 : 0.7, depthTest: false }),
      );
      ring.position.copy(at);
      ring.renderOrder = 2;
      const label = tag(`${i + 1}: ${r.roi_id}${r.status ? ` (${r.status})` : ''}`, hex(color));
      label.position.copy(at).add(new THREE.Vector3(0, -0.03, 0)); // camera frame: -y is up
      this.group.add(ring, label);
      if (!selected && r.p0 && r.nz) { // another ROI's plane, as placed or saved
        const disc = new THREE.Mesh(
          new THREE.CircleGeometry(0.035, 32),
          new THREE.MeshBasicMaterial({ color: PALETTE.demonstrated, transparent: true, opacity: 0.3, side: THREE.DoubleSide, depthWrite: false }),
        );
        disc.add(circleOutline(0.035, PALETTE.demonstrated, { depthTest: false, opacity: 0.8 }));
        disc.position.set(...r.p0);
        disc.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), new THREE.Vector3(...r.nz).normalize());
        this.group.add(disc);
      }
    });
    return true;
  }
}

// The canvas editor: what can be grabbed (handles, obstacle vertices and bodies), dragging it, and
// the tools that draw a new rectangle or polygon. It changes the scene document through the
// page's `host` (see app.js) and never judges the result: the core validates after every change.

import { barEnds, elbowOf, forwardKinematics, nearestTurn, solveIk } from './kinematics.js';
import { obstacleAt, pick, rectangle, roundTo, translate } from './geometry.js';

const mm = (v) => roundTo(v, 3);       // positions are written to the millimetre
const urad = (v) => roundTo(v, 6);     // angles to the microradian
const turnHandlePx = 24;               // the rotation handle sits this far beyond the bar's end B
const grabPx = { handle: 10, vertex: 7, edge: 4 };
const minBoxPx = 4;                    // a smaller rectangle is taken for a stray click

export class Editor {
  /**
   * host: scene() drawable scene or null; doc() the document (mutable); view() the last drawn view;
   * config() 'start' | 'goal' being edited; selected / select(i); live() after a change during a
   * drag; begin() -> token, end(token) to record a drag as one edit; commit(mutate) for a one-shot
   * edit; planView() / leavePlanView(); redraw(); toolChanged(tool).
   */
  constructor(canvas, host) {
    this.canvas = canvas;
    this.host = host;
    this.tool = 'select';
    this.drag = null;
    this.polygon = [];     // world points of the polygon being drawn
    this.box = null;       // [corner, corner] of the rectangle being drawn
    this.pointer = null;   // last world point under the pointer
    this.pressed = null;   // where the pointer went down with the polygon tool
    canvas.addEventListener('pointerdown', (e) => this.pointerDown(e));
    canvas.addEventListener('pointermove', (e) => this.pointerMove(e));
    canvas.addEventListener('pointerup', (e) => this.pointerUp(e));
    canvas.addEventListener('pointercancel', (e) => this.pointerUp(e, true));
    canvas.addEventListener('click', (e) => this.click(e));
  }

  setTool(tool) {
    if (tool !== 'select') this.host.leavePlanView();
    this.tool = tool;
    this.polygon = [];
    this.box = null;
    this.canvas.dataset.tool = tool;
    this.host.toolChanged(tool);
    this.host.redraw();
  }

  /** Escape: drops the shape being drawn and goes back to selecting. */
  cancelTool() {
    if (this.tool === 'select') return false;
    this.setTool('select');
    return true;
  }

  /** Backspace while drawing a polygon: takes its last vertex back. */
  dropLastVertex() {
    if (this.tool !== 'polygon' || this.polygon.length === 0) return false;
    this.polygon.pop();
    this.host.redraw();
    return true;
  }

  /** Enter or double-click: closes the polygon being drawn (three vertices at least). */
  closePolygon() {
    if (this.tool !== 'polygon' || this.polygon.length < 3) return false;
    const polygon = this.polygon.map(([x, y]) => [mm(x), mm(y)]);
    this.addObstacle(polygon);
    return true;
  }

  addObstacle(polygon) {
    let index = -1;
    this.host.commit((doc) => {
      if (!Array.isArray(doc.obstacles)) doc.obstacles = [];
      doc.obstacles.push({ polygon });
      index = doc.obstacles.length - 1;
    });
    this.setTool('select');
    this.host.select(index);
  }

  /** What the drawing shows of the tool in use: the outline of the shape being drawn. */
  preview() {
    if (this.tool === 'rect' && this.box) return { points: rectangle(...this.box), closed: true };
    if (this.tool === 'polygon' && this.polygon.length) {
      const points = this.pointer ? [...this.polygon, this.pointer] : this.polygon;
      return { points, closed: false };
    }
    return null;
  }

  /** The handles of the configuration being edited, in canvas px, most specific first. */
  handles() {
    const scene = this.host.scene();
    const view = this.host.view();
    if (!scene || !view || this.host.planView()) return [];
    const which = this.host.config();
    const config = scene[which];
    const out = [];
    const [a, b] = barEnds(scene.object.length, config.object).map((p) => view.toCanvas(p));
    const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
    const ux = len > 1e-9 ? (b[0] - a[0]) / len : 1;
    const uy = len > 1e-9 ? (b[1] - a[1]) / len : 0;
    out.push({ kind: 'bar-turn', config: which, at: [b[0] + ux * turnHandlePx, b[1] + uy * turnHandlePx], from: b, radius: grabPx.handle });
    scene.arms.forEach((arm, i) => {
      const joints = forwardKinematics(arm.base, arm.links, config.arms[i]);
      out.push({ kind: 'effector', config: which, arm: i, at: view.toCanvas(joints[joints.length - 1]), radius: grabPx.handle, colorIndex: i });
    });
    out.push({ kind: 'bar-move', config: which, at: view.toCanvas(config.object), radius: grabPx.handle });
    scene.arms.forEach((arm, i) => out.push({ kind: 'base', arm: i, at: view.toCanvas(arm.base), radius: grabPx.handle }));
    const selected = this.host.selected();
    const obstacle = scene.obstacles[selected];
    if (obstacle?.polygon) {
      obstacle.polygon.forEach((p, v) => out.push({ kind: 'vertex', obstacle: selected, vertex: v, at: view.toCanvas(p), radius: grabPx.vertex }));
    }
    return out;
  }

  /** What lies under a canvas point: a handle, a vertex of any obstacle, or an obstacle. */
  hit(px) {
    const scene = this.host.scene();
    const view = this.host.view();
    if (!scene || !view) return null;
    const handle = pick(this.handles(), px);
    if (handle) return handle;
    const vertices = [];
    scene.obstacles.forEach((o) => o.polygon?.forEach((p, v) => {
      vertices.push({ kind: 'vertex', obstacle: o.index, vertex: v, at: view.toCanvas(p), radius: grabPx.vertex });
    }));
    const vertex = pick(vertices, px);
    if (vertex) return vertex;
    const polygons = scene.obstacles.map((o) => o.polygon ?? []);
    const index = obstacleAt(polygons, view.toWorld(px), grabPx.edge / view.scale);
    return index >= 0 ? { kind: 'obstacle', obstacle: index } : null;
  }

  canvasPoint(e) {
    const r = this.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  pointerDown(e) {
    if (e.button !== 0) return;
    const view = this.host.view();
    const scene = this.host.scene();
    if (!view || !scene) return;
    const px = this.canvasPoint(e);
    const world = view.toWorld(px);
    this.pointer = world;
    if (this.tool === 'rect') {
      this.box = [world, world];
      this.canvas.setPointerCapture(e.pointerId);
      this.host.redraw();
      return;
    }
    if (this.tool === 'polygon') {
      // Pointer events carry fractions of a pixel, clicks whole pixels: the vertex is placed here.
      this.pressed = world;
      return;
    }
    if (this.tool !== 'select') return;
    const target = this.hit(px);
    if (!target) {
      this.host.select(-1);
      return;
    }
    e.preventDefault();
    this.canvas.setPointerCapture(e.pointerId);
    if (target.kind === 'obstacle' || target.kind === 'vertex') this.host.select(target.obstacle);
    this.host.leavePlanView();
    this.drag = this.startDrag(target, world);
    this.canvas.dataset.dragging = 'true';
  }

  // A drag keeps the values it started from, so that each move is computed from them afresh.
  startDrag(target, world) {
    const doc = this.host.doc();
    const drag = { target, from: world, token: this.host.begin(), moved: false };
    switch (target.kind) {
      case 'obstacle':
        drag.polygon = doc.obstacles[target.obstacle].polygon.map((p) => p.slice());
        break;
      case 'vertex':
        drag.point = doc.obstacles[target.obstacle].polygon[target.vertex].slice();
        break;
      case 'base':
        drag.point = doc.arms[target.arm].base.slice();
        break;
      case 'bar-move':
      case 'bar-turn':
        drag.pose = doc[target.config].object.slice();
        break;
      case 'effector':
        // The posture stays the one the drag began with, even through a straight arm.
        drag.elbow = elbowOf(doc[target.config].arms[target.arm]);
        break;
      default:
        break;
    }
    return drag;
  }

  pointerMove(e) {
    const view = this.host.view();
    if (!view) return;
    const px = this.canvasPoint(e);
    const world = view.toWorld(px);
    this.pointer = world;
    if (this.tool === 'rect' && this.box) {
      this.box[1] = world;
      this.host.redraw();
      return;
    }
    if (this.tool === 'polygon') {
      this.host.redraw();
      return;
    }
    if (!this.drag) {
      const target = this.tool === 'select' ? this.hit(px) : null;
      this.canvas.dataset.hover = target ? target.kind : '';
      return;
    }
    this.moveTo(world);
  }

  moveTo(world) {
    const { drag } = this;
    const doc = this.host.doc();
    const scene = this.host.scene();
    const dx = world[0] - drag.from[0];
    const dy = world[1] - drag.from[1];
    const t = drag.target;
    switch (t.kind) {
      case 'obstacle':
        doc.obstacles[t.obstacle].polygon = translate(drag.polygon, dx, dy).map(([x, y]) => [mm(x), mm(y)]);
        break;
      case 'vertex':
        doc.obstacles[t.obstacle].polygon[t.vertex] = [mm(drag.point[0] + dx), mm(drag.point[1] + dy)];
        break;
      case 'base':
        doc.arms[t.arm].base = [mm(drag.point[0] + dx), mm(drag.point[1] + dy)];
        break;
      case 'bar-move':
        doc[t.config].object = [mm(drag.pose[0] + dx), mm(drag.pose[1] + dy), drag.pose[2]];
        break;
      case 'bar-turn': {
        const theta = Math.atan2(world[1] - drag.pose[1], world[0] - drag.pose[0]);
        const previous = doc[t.config].object[2];
        doc[t.config].object = [drag.pose[0], drag.pose[1], urad(nearestTurn(theta, previous))];
        break;
      }
      case 'effector': {
        if (!scene) return;
        const arm = scene.arms[t.arm];
        const current = doc[t.config].arms[t.arm];
        const q = solveIk(arm.base, arm.links, current, world, { elbow: drag.elbow, limits: arm.limits });
        doc[t.config].arms[t.arm] = q.map(urad);
        break;
      }
      default:
        return;
    }
    drag.moved = true;
    this.host.live();
  }

  pointerUp(e, cancelled = false) {
    if (this.canvas.hasPointerCapture?.(e.pointerId)) this.canvas.releasePointerCapture(e.pointerId);
    if (this.tool === 'rect' && this.box) {
      const view = this.host.view();
      const [a, b] = this.box;
      this.box = null;
      const pa = view.toCanvas(a);
      const pb = view.toCanvas(b);
      if (!cancelled && Math.abs(pa[0] - pb[0]) >= minBoxPx && Math.abs(pa[1] - pb[1]) >= minBoxPx) {
        this.addObstacle(rectangle(a, b).map(([x, y]) => [mm(x), mm(y)]));
      } else {
        this.host.redraw();
      }
      return;
    }
    if (!this.drag) return;
    const { drag } = this;
    this.drag = null;
    delete this.canvas.dataset.dragging;
    this.host.end(drag.token);
  }

  click(e) {
    if (this.tool !== 'polygon') return;
    const view = this.host.view();
    if (!view) return;
    // The second click of a double-click closes the polygon; the first one placed its last vertex.
    if (e.detail >= 2) {
      this.closePolygon();
      return;
    }
    this.polygon.push(this.pressed ?? view.toWorld(this.canvasPoint(e)));
    this.pressed = null;
    this.host.redraw();
  }
}

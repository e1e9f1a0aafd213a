// The picture of the canvas: the scene's start and goal being edited, or the plan at a time of
// its timeline, as the bodies and marks draw.js draws.

import { graspPoint } from './kinematics.js';
import { bodiesAt, configAt, heldGrasps } from './timeline.js';

function poseOf(scene, config, look) {
  const bodies = bodiesAt(scene, config);
  return {
    ...look,
    arms: bodies.arms,
    bar: bodies.bar,
    grasps: scene.object.grasp.map((g) => graspPoint(g, config.object)),
  };
}

function redOf(bodies, which) {
  const links = [new Set(), new Set()];
  let bar = false;
  for (const body of bodies) {
    if (body.config !== which) continue;
    if (body.kind === 'link') links[body.arm].add(body.link);
    if (body.kind === 'bar') bar = true;
  }
  return { links, bar };
}

/**
 * What draw.js draws: the plan at `time` on `timeline` (its trace when `trace`), or without a
 * timeline the scene's start and goal, `config` ('start' or 'goal') on top with the editor's
 * `handles` and `preview`, and the bodies of `red` (the core's collision messages) in red.
 */
export function scenePicture({ scene, red: bodies, config: edited, selected, timeline, time, trace: traced, handles, preview }) {
  if (!scene) return null;
  if (timeline) {
    const t = time;
    const config = configAt(timeline, t);
    const poses = [{ ...poseOf(scene, scene.goal, { alpha: 0.25, dashed: true }), arms: [] }];
    if (config) {
      poses.push({ ...poseOf(scene, config, { alpha: 1, dashed: false }), tag: '' });
    }
    const held = config ? heldGrasps(timeline, config.segment).map(({ arm, grasp }) => ({
      arm, at: graspPoint(scene.object.grasp[grasp], config.object),
    })) : [];
    const trace = traced ? timeline.trace.filter((m) => m.time <= t).map((m) => m.bar) : [];
    return { scene, poses, red: null, selected, handles: [], trace, held };
  }
  const red = { obstacles: new Set(), wall: false };
  for (const body of bodies) {
    if (body.kind === 'obstacle') red.obstacles.add(body.index);
    if (body.kind === 'wall') red.wall = true;
  }
  // The configuration being edited is drawn on top and in full; the other one faded.
  const order = edited === 'start' ? ['goal', 'start'] : ['start', 'goal'];
  const poses = order.map((which) => ({
    ...poseOf(scene, scene[which], { alpha: which === edited ? 1 : 0.35, dashed: which === 'goal' }),
    tag: which,
    red: redOf(bodies, which),
  }));
  return {
    scene,
    poses,
    red,
    selected,
    handles,
    preview: preview?.points ?? null,
    previewClosed: preview?.closed ?? false,
    trace: [],
    held: [],
  };
}

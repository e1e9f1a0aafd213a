// Drawing on the canvas (world metres, y up): the workspace, obstacles, arms and bar at the start,
// the goal or a moment of the plan, bodies in collision in red, the editor's handles, the bar's
// trace and grasp markers. What to draw is decided by the caller (a "picture"); this module only
// draws it.

import { centroid } from './geometry.js';

const marginPx = 28;

/** The map from world metres to canvas pixels that fits the workspace in a width x height box. */
export function fitView(workspace, width, height) {
  const [x0, y0] = workspace.min;
  const [x1, y1] = workspace.max;
  const scale = Math.max(
    1e-9,
    Math.min((width - 2 * marginPx) / (x1 - x0), (height - 2 * marginPx) / (y1 - y0)),
  );
  const left = (width - scale * (x1 - x0)) / 2;
  const top = (height - scale * (y1 - y0)) / 2;
  return {
    scale,  // px per metre
    toCanvas: ([x, y]) => [left + (x - x0) * scale, top + (y1 - y) * scale],
    toWorld: ([px, py]) => [x0 + (px - left) / scale, y1 - (py - top) / scale],
  };
}

function palette(canvas) {
  const css = getComputedStyle(canvas);
  const read = (name, fallback) => css.getPropertyValue(name).trim() || fallback;
  return {
    ink: read('--ink', '#1d232b'),
    muted: read('--muted', '#65707d'),
    arms: [read('--arm1', '#1f6feb'), read('--arm2', '#d9480f')],
    bar: read('--bar', '#2f9e44'),
    obstacle: read('--obstacle', '#8d96a0'),
    collide: read('--collide', '#e03131'),
    select: read('--select', '#7048e8'),
    trace: read('--trace', '#8a8a8a'),
  };
}

function polyline(ctx, view, points) {
  ctx.beginPath();
  points.forEach((p, i) => {
    const [x, y] = view.toCanvas(p);
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  });
}

// A halo of the background's colour keeps a label legible over lines of any colour.
function label(ctx, text, [x, y], color, halo = 'rgba(255, 255, 255, 0.85)') {
  ctx.save();
  ctx.font = '12px system-ui, sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.lineWidth = 3;
  ctx.lineJoin = 'round';
  ctx.strokeStyle = halo;
  ctx.strokeText(text, x, y);
  ctx.fillStyle = color;
  ctx.fillText(text, x, y);
  ctx.restore();
}

// Links are capsules of the arm's radius; a thin floor keeps radius-0 arms visible. `red` holds
// the indices of links in collision.
function drawArm(ctx, view, joints, radius, color, look, red, colors) {
  ctx.save();
  ctx.globalAlpha = look.alpha;
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  ctx.lineWidth = Math.max(3, 2 * radius * view.scale);
  if (look.dashed) ctx.setLineDash([8, 6]);
  for (let k = 0; k + 1 < joints.length; ++k) {
    ctx.strokeStyle = red.has(k) ? colors.collide : color;
    polyline(ctx, view, [joints[k], joints[k + 1]]);
    ctx.stroke();
  }
  ctx.setLineDash([]);
  ctx.strokeStyle = color;
  joints.forEach((p, k) => {
    const [x, y] = view.toCanvas(p);
    ctx.fillStyle = k === 0 ? color : '#ffffff';
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    if (k === 0) ctx.rect(x - 6, y - 6, 12, 12);
    else ctx.arc(x, y, k === joints.length - 1 ? 3.5 : 3, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  });
  ctx.restore();
}

function drawBar(ctx, view, bar, grasps, radius, color, look, tag) {
  ctx.save();
  ctx.globalAlpha = look.alpha;
  ctx.strokeStyle = color;
  ctx.lineCap = 'round';
  ctx.lineWidth = Math.max(5, 2 * radius * view.scale);
  if (look.dashed) ctx.setLineDash([10, 6]);
  polyline(ctx, view, bar);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = '#ffffff';
  ctx.lineWidth = 1.5;
  for (const g of grasps) {
    const [x, y] = view.toCanvas(g);
    ctx.beginPath();
    ctx.arc(x, y, 3, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
  ctx.restore();
  const [a, b] = bar.map((p) => view.toCanvas(p));
  label(ctx, 'A', [a[0], a[1] - 12], color);
  label(ctx, 'B', [b[0], b[1] - 12], color);
  if (tag) label(ctx, tag, [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2 + 20], color);
}

function drawHandle(ctx, handle, colors) {
  const [x, y] = handle.at;
  ctx.save();
  ctx.lineWidth = handle.active ? 2.5 : 1.5;
  ctx.strokeStyle = handle.colorIndex === undefined ? colors.ink : colors.arms[handle.colorIndex];
  ctx.fillStyle = '#ffffff';
  ctx.beginPath();
  switch (handle.kind) {
    case 'vertex':
      ctx.strokeStyle = colors.select;
      ctx.rect(x - 4, y - 4, 8, 8);
      break;
    case 'bar-move':
      ctx.moveTo(x, y - 7);
      ctx.lineTo(x + 7, y);
      ctx.lineTo(x, y + 7);
      ctx.lineTo(x - 7, y);
      ctx.closePath();
      break;
    case 'bar-turn':
      if (handle.from) {
        ctx.save();
        ctx.setLineDash([3, 3]);
        ctx.moveTo(...handle.from);
        ctx.lineTo(x, y);
        ctx.stroke();
        ctx.restore();
        ctx.beginPath();
      }
      ctx.arc(x, y, 6, 0, 2 * Math.PI);
      break;
    case 'effector':
      ctx.arc(x, y, 7, 0, 2 * Math.PI);
      ctx.fillStyle = 'rgba(255, 255, 255, 0.5)';
      break;
    default:
      return ctx.restore();
  }
  ctx.fill();
  ctx.stroke();
  ctx.restore();
}

/**
 * Draws a picture and returns the view used (null when there is nothing to draw):
 *   scene    drawable()'s output
 *   poses    [{alpha, dashed, tag, arms: [joints, joints] (or none), bar: [A, B], grasps, red}],
 *            drawn in order
 *            red: {links: [Set, Set] of link indices, bar: boolean}
 *   red      {obstacles: Set of indices, wall: boolean}
 *   selected index of the selected obstacle, or -1
 *   handles  [{kind, at: [px, py], config, color, from}]
 *   preview  [[x, y], ...] of an obstacle being drawn, or null
 *   trace    [[A, B], ...] bar outlines, or []
 *   held     [{at: [x, y], arm}] grasp points held now
 */
export function drawPicture(canvas, picture) {
  const dpr = window.devicePixelRatio || 1;
  const width = canvas.clientWidth;
  const height = canvas.clientHeight;
  canvas.width = Math.round(width * dpr);
  canvas.height = Math.round(height * dpr);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, width, height);
  if (!picture) return null;

  const { scene } = picture;
  const colors = palette(canvas);
  const view = fitView(scene.workspace, width, height);
  const { min, max } = scene.workspace;

  // The workspace rectangle is a wall.
  ctx.save();
  ctx.fillStyle = '#ffffff';
  ctx.strokeStyle = picture.red?.wall ? colors.collide : colors.ink;
  ctx.lineWidth = picture.red?.wall ? 4 : 2;
  polyline(ctx, view, [min, [max[0], min[1]], max, [min[0], max[1]]]);
  ctx.closePath();
  ctx.fill();
  ctx.stroke();
  ctx.restore();

  for (const obstacle of scene.obstacles) {
    if (!obstacle.polygon) continue;
    const red = picture.red?.obstacles?.has(obstacle.index);
    const selected = picture.selected === obstacle.index;
    ctx.save();
    // A translucent red, so that a red body over it still shows.
    ctx.fillStyle = colors.obstacle;
    ctx.strokeStyle = selected ? colors.select : red ? colors.collide : colors.ink;
    polyline(ctx, view, obstacle.polygon);
    ctx.closePath();
    ctx.fill();
    if (red) {
      ctx.fillStyle = colors.collide;
      ctx.globalAlpha = 0.55;
      ctx.fill();
      ctx.globalAlpha = 1;
    }
    ctx.lineWidth = selected ? 3 : red ? 2 : 1;
    ctx.stroke();
    ctx.restore();
  }

  if (picture.trace?.length) {
    ctx.save();
    ctx.strokeStyle = colors.trace;
    ctx.globalAlpha = 0.6;
    ctx.lineWidth = 1;
    for (const bar of picture.trace) {
      polyline(ctx, view, bar);
      ctx.stroke();
    }
    ctx.restore();
  }

  if (picture.preview?.length) {
    ctx.save();
    ctx.strokeStyle = colors.select;
    ctx.fillStyle = 'rgba(112, 72, 232, 0.15)';
    ctx.lineWidth = 2;
    ctx.setLineDash([6, 4]);
    polyline(ctx, view, picture.preview);
    if (picture.previewClosed) ctx.closePath();
    ctx.fill();
    ctx.stroke();
    ctx.restore();
  }

  for (const pose of picture.poses) {
    const redLinks = pose.red?.links ?? [new Set(), new Set()];
    const look = { alpha: pose.alpha ?? 1, dashed: Boolean(pose.dashed) };
    drawBar(ctx, view, pose.bar, pose.grasps ?? [], scene.object.radius,
      pose.red?.bar ? colors.collide : colors.bar, look, pose.tag);
    (pose.arms ?? []).forEach((joints, i) => {
      drawArm(ctx, view, joints, scene.arms[i].radius, colors.arms[i], look, redLinks[i], colors);
    });
  }

  for (const g of picture.held ?? []) {
    const [x, y] = view.toCanvas(g.at);
    ctx.save();
    ctx.fillStyle = colors.arms[g.arm];
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(x, y, 6, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    ctx.restore();
  }

  // Names last, so that no arm hides them.
  for (const obstacle of scene.obstacles) {
    if (!obstacle.polygon) continue;
    const name = obstacle.name || `obstacle ${obstacle.index + 1}`;
    label(ctx, name, view.toCanvas(centroid(obstacle.polygon)), '#ffffff', colors.ink);
  }
  scene.arms.forEach((arm, i) => {
    const [x, y] = view.toCanvas(arm.base);
    label(ctx, arm.name || `arm ${i + 1}`, [x, y + 16], colors.arms[i]);
  });

  for (const handle of picture.handles ?? []) drawHandle(ctx, handle, colors);
  return view;
}

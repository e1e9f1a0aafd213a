// Drawing of a scene on a canvas from describeScene's output (world metres, y up).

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
  };
}

/** Area centroid of a polygon, or the mean of its vertices when the area vanishes. */
function centroid(polygon) {
  let area = 0;
  let cx = 0;
  let cy = 0;
  for (let i = 0; i < polygon.length; ++i) {
    const [ax, ay] = polygon[i];
    const [bx, by] = polygon[(i + 1) % polygon.length];
    const w = ax * by - bx * ay;
    area += w;
    cx += (ax + bx) * w;
    cy += (ay + by) * w;
  }
  if (Math.abs(area) < 1e-12) {
    const n = polygon.length;
    return [polygon.reduce((s, p) => s + p[0], 0) / n, polygon.reduce((s, p) => s + p[1], 0) / n];
  }
  return [cx / (3 * area), cy / (3 * area)];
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

// Links are capsules of the arm's radius; a thin floor keeps radius-0 arms visible.
function drawArm(ctx, view, joints, radius, color, goal) {
  ctx.save();
  ctx.globalAlpha = goal ? 0.35 : 1;
  ctx.strokeStyle = color;
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  ctx.lineWidth = Math.max(3, 2 * radius * view.scale);
  if (goal) ctx.setLineDash([8, 6]);
  polyline(ctx, view, joints);
  ctx.stroke();
  ctx.setLineDash([]);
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

function drawBar(ctx, view, config, radius, color, goal, tag) {
  ctx.save();
  ctx.globalAlpha = goal ? 0.35 : 1;
  ctx.strokeStyle = color;
  ctx.lineCap = 'round';
  ctx.lineWidth = Math.max(5, 2 * radius * view.scale);
  if (goal) ctx.setLineDash([10, 6]);
  polyline(ctx, view, config.bar);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = '#ffffff';
  ctx.lineWidth = 1.5;
  for (const g of config.grasp_points) {
    const [x, y] = view.toCanvas(g);
    ctx.beginPath();
    ctx.arc(x, y, 3, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
  ctx.restore();
  const [a, b] = config.bar.map((p) => view.toCanvas(p));
  label(ctx, 'A', [a[0], a[1] - 12], color);
  label(ctx, 'B', [b[0], b[1] - 12], color);
  label(ctx, tag, [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2 + 14], color);
}

/** Draws workspace, obstacles, the arms at start (solid) and goal (faded) and the bar at both. */
export function drawScene(canvas, described) {
  const dpr = window.devicePixelRatio || 1;
  const width = canvas.clientWidth;
  const height = canvas.clientHeight;
  canvas.width = Math.round(width * dpr);
  canvas.height = Math.round(height * dpr);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, width, height);
  if (!described) return null;

  const { scene, start, goal } = described;
  const colors = palette(canvas);
  const view = fitView(scene.workspace, width, height);
  const { min, max } = scene.workspace;

  // The workspace rectangle is a wall.
  ctx.save();
  ctx.fillStyle = '#ffffff';
  ctx.strokeStyle = colors.ink;
  ctx.lineWidth = 2;
  polyline(ctx, view, [min, [max[0], min[1]], max, [min[0], max[1]]]);
  ctx.closePath();
  ctx.fill();
  ctx.stroke();
  ctx.restore();

  for (const obstacle of scene.obstacles) {
    ctx.save();
    ctx.fillStyle = colors.obstacle;
    ctx.strokeStyle = colors.ink;
    ctx.lineWidth = 1;
    polyline(ctx, view, obstacle.polygon);
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
    ctx.restore();
  }

  // Goal first, so that the solid start reads on top where they overlap.
  for (const [config, isGoal, tag] of [[goal, true, 'goal'], [start, false, 'start']]) {
    drawBar(ctx, view, config, scene.object.radius, colors.bar, isGoal, tag);
    config.arms.forEach((joints, i) => {
      drawArm(ctx, view, joints, scene.arms[i].radius, colors.arms[i], isGoal);
    });
  }
  // Names last, so that no arm hides them.
  scene.obstacles.forEach((obstacle, i) => {
    const name = obstacle.name || `obstacle ${i + 1}`;
    label(ctx, name, view.toCanvas(centroid(obstacle.polygon)), '#ffffff', colors.ink);
  });
  scene.arms.forEach((arm, i) => {
    const [x, y] = view.toCanvas(arm.base);
    label(ctx, arm.name, [x, y + 16], colors.arms[i]);
  });
  return view;
}

// Plane geometry for the editor's hit tests and shapes. Points are [x, y] arrays.

/** Even-odd test; a point on the boundary may fall either way (hit tests add a tolerance). */
export function pointInPolygon([x, y], polygon) {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const [xi, yi] = polygon[i];
    const [xj, yj] = polygon[j];
    if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** Distance from p to the segment ab. */
export function distanceToSegment(p, a, b) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.min(1, Math.max(0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2)) : 0;
  return Math.hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dy));
}

/** Distance from p to the boundary of a closed polygon. */
export function distanceToPolygonEdge(p, polygon) {
  let best = Infinity;
  for (let i = 0; i < polygon.length; ++i) {
    best = Math.min(best, distanceToSegment(p, polygon[i], polygon[(i + 1) % polygon.length]));
  }
  return best;
}

/** Area centroid of a polygon, or the mean of its vertices when the area vanishes. */
export function centroid(polygon) {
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

/** The axis-aligned rectangle with corners a and b, counter-clockwise from its lowest left. */
export function rectangle(a, b) {
  const x0 = Math.min(a[0], b[0]);
  const x1 = Math.max(a[0], b[0]);
  const y0 = Math.min(a[1], b[1]);
  const y1 = Math.max(a[1], b[1]);
  return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
}

/** The polygon moved by (dx, dy). */
export function translate(polygon, dx, dy) {
  return polygon.map(([x, y]) => [x + dx, y + dy]);
}

/** Rounds to `digits` decimals, so that dragged coordinates stay readable in the saved file. */
export function roundTo(value, digits) {
  const f = 10 ** digits;
  return Math.round(value * f) / f;
}

/**
 * The nearest of `targets` (each with a canvas point `at` and a `radius` in px) within its radius
 * of `point`; on a tie the earlier target wins, so callers list the most specific first.
 */
export function pick(targets, point) {
  let best = null;
  let bestDistance = Infinity;
  for (const target of targets) {
    const d = Math.hypot(target.at[0] - point[0], target.at[1] - point[1]);
    if (d <= target.radius && d < bestDistance) {
      best = target;
      bestDistance = d;
    }
  }
  return best;
}

/**
 * The obstacle under a world point: the last drawn (topmost) whose polygon contains it or whose
 * edge lies within `tolerance` metres; -1 for none.
 */
export function obstacleAt(polygons, point, tolerance) {
  for (let i = polygons.length - 1; i >= 0; --i) {
    const polygon = polygons[i];
    if (pointInPolygon(point, polygon) || distanceToPolygonEdge(point, polygon) <= tolerance) return i;
  }
  return -1;
}

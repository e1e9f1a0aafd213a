// The scene format's kinematics for drawing and dragging (spec/scene-format.md, "Geometry and
// kinematics"): joint points of an arm, the bar's ends and grasp points, and the inverse kinematics
// that turns a dragged effector into joint values. Whether a configuration is valid is the core's
// question (validateScene), never this module's.

const turn = 2 * Math.PI;

/** Joint points p0 (the base) .. pn (the effector) of an arm with joint values q. */
export function forwardKinematics(base, links, q) {
  const points = [[base[0], base[1]]];
  let phi = 0;
  let [x, y] = base;
  for (let k = 0; k < links.length; ++k) {
    phi += q[k];
    x += links[k] * Math.cos(phi);
    y += links[k] * Math.sin(phi);
    points.push([x, y]);
  }
  return points;
}

/** The bar's ends A and B at pose [x, y, theta]. */
export function barEnds(length, pose) {
  const [x, y, theta] = pose;
  const dx = (length / 2) * Math.cos(theta);
  const dy = (length / 2) * Math.sin(theta);
  return [[x - dx, y - dy], [x + dx, y + dy]];
}

/** Grasp point j in the world at pose [x, y, theta]; `local` is [u, v] in the bar's frame. */
export function graspPoint(local, pose) {
  const [x, y, theta] = pose;
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  return [x + c * local[0] - s * local[1], y + s * local[0] + c * local[1]];
}

/** `angle` shifted by whole turns to lie nearest `reference`. */
export function nearestTurn(angle, reference) {
  return angle + turn * Math.round((reference - angle) / turn);
}

/** `angle` by whole turns into [lo, hi] when some shift fits, else nearest `reference`. */
function placeAngle(angle, reference, limit) {
  const near = nearestTurn(angle, reference);
  if (!limit) return near;
  const [lo, hi] = limit;
  if (near >= lo && near <= hi) return near;
  const inside = lo + ((((angle - lo) % turn) + turn) % turn);
  return inside <= hi ? inside : near;
}

/** +1 or -1: the side the elbow (joint 2) bends to; a straight arm counts as +1. */
export function elbowOf(q) {
  return Math.sin(q[1]) < 0 ? -1 : 1;
}

/**
 * Joint values that put the effector at `target`, or as near as the arm reaches. Links 3..n keep
 * their absolute angles (a 3-link arm keeps its last link's direction), so only joints 1 and 2
 * solve the two-link problem for the wrist; `elbow` (+1 or -1) picks the posture, by default the
 * current one. Each joint is turned to the value nearest its current one (inside its limits when
 * a whole turn allows it), so that a drag moves the joints continuously.
 */
export function solveIk(base, links, q, target, { elbow = elbowOf(q), limits = [] } = {}) {
  const points = forwardKinematics(base, links, q);
  const n = links.length;
  // The wrist: where link 2 ends once the fixed tail of links 3..n is taken off the target.
  const tail = [points[n][0] - points[2][0], points[n][1] - points[2][1]];
  const wx = target[0] - tail[0] - base[0];
  const wy = target[1] - tail[1] - base[1];
  const [l1, l2] = links;
  const reachMin = Math.abs(l1 - l2);
  const reachMax = l1 + l2;
  let d = Math.hypot(wx, wy);
  const direction = d > 1e-12 ? Math.atan2(wy, wx) : q[0];  // at the base any direction will do
  d = Math.min(Math.max(d, reachMin), reachMax);
  const cos2 = Math.min(1, Math.max(-1, (d * d - l1 * l1 - l2 * l2) / (2 * l1 * l2)));
  const q2 = (elbow < 0 ? -1 : 1) * Math.acos(cos2);
  const q1 = direction - Math.atan2(l2 * Math.sin(q2), l1 + l2 * Math.cos(q2));

  const out = q.slice();
  out[0] = placeAngle(q1, q[0], limits[0]);
  out[1] = placeAngle(q2, q[1], limits[1]);
  if (n > 2) {
    // phi_3 stays: q3 absorbs the change of phi_2 = q1 + q2.
    const phi3 = q[0] + q[1] + q[2];
    out[2] = placeAngle(phi3 - out[0] - out[1], q[2], limits[2]);
  }
  return out;
}

/** The other elbow posture with the effector (and links 3..n) where they are. */
export function flipElbow(base, links, q, limits = []) {
  const points = forwardKinematics(base, links, q);
  return solveIk(base, links, q, points[points.length - 1], { elbow: -elbowOf(q), limits });
}

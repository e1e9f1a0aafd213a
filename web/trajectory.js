// The plan's timed trajectory (the core's exportTrajectory: a `dualarm-trajectory/1` document, as
// `dualarm export` writes it) laid out for the player. The player's clock is the trajectory's: each
// sample is a waypoint at its time_from_start, so that the drawn configuration at time t is
// interpolated between the two samples around t (web/timeline.js configAt), the arms' joints from
// the points' positions and the bar from object_poses.

import { timedTimeline } from './timeline.js';

export const trajectoryFormat = 'dualarm-trajectory/1';

const segmentKinds = new Set(['transfer', 'one_arm_transit', 'two_arm_transit']);

function fail(path, what) {
  throw new Error(`trajectory: ${path}: ${what}`);
}

const finite = (x) => typeof x === 'number' && Number.isFinite(x);

function numbers(value, count, path) {
  if (!Array.isArray(value) || value.length !== count || !value.every(finite)) {
    fail(path, `must be ${count} finite numbers (got ${Array.isArray(value) ? value.length : typeof value})`);
  }
  return value;
}

function index(value, below, path) {
  if (!Number.isInteger(value) || value < 0 || value >= below) {
    fail(path, `must be an integer from 0 to ${below - 1} (got ${JSON.stringify(value)})`);
  }
  return value;
}

/** Seconds of a time_from_start {sec, nanosec}. */
export function pointTime(point, path = 'point') {
  const t = point?.time_from_start;
  if (!Number.isInteger(t?.sec) || !Number.isInteger(t?.nanosec) || t.nanosec < 0 || t.nanosec >= 1e9) {
    fail(`${path}.time_from_start`, 'must be {sec, nanosec} with integers, nanosec from 0 to 999999999');
  }
  return t.sec + t.nanosec / 1e9;
}

/**
 * The trajectory document (parsed) laid out for the player, in planTimeline's shape: {duration,
 * segments: [{kind, arm, pairing, start, end, times, waypoints}], events, trace}, plus clock
 * ('trajectory'), rateHz, samples (the number of points) and grips (the document's events: {time,
 * arm, type, graspPoint}). `scene` is drawable()'s output, and the positions are both planar arms'
 * joints, arm 0 first (an export without a mapping). The timeline's events (grasp, ungrasp,
 * regrasp, swap) are derived from the segments as planTimeline does and placed at the
 * trajectory's grip times. Throws an Error naming the first thing that does not fit.
 */
export function trajectoryTimeline(scene, doc) {
  if (doc === null || typeof doc !== 'object') fail('document', 'must be a JSON object');
  if (doc.format !== trajectoryFormat) {
    fail('format', `must be '${trajectoryFormat}' (got ${JSON.stringify(doc.format)})`);
  }
  const counts = scene.arms.map((arm) => arm.links.length);
  const width = counts[0] + counts[1];
  const { points, object_poses: poses } = doc;
  if (!Array.isArray(points) || points.length === 0) fail('points', 'must be a non-empty array');
  if (!Array.isArray(poses) || poses.length !== points.length) {
    fail('object_poses', `must hold one pose per point (${points.length})`);
  }
  if (!finite(doc.rate_hz) || doc.rate_hz <= 0) fail('rate_hz', 'must be a positive number');

  // One waypoint per sample; times strictly increasing.
  const times = [];
  const waypoints = [];
  points.forEach((point, k) => {
    const t = pointTime(point, `points[${k}]`);
    if (k > 0 && !(t > times[k - 1])) fail(`points[${k}].time_from_start`, 'times must increase strictly');
    const q = numbers(point.positions, width, `points[${k}].positions`);
    times.push(t);
    waypoints.push({
      arms: [q.slice(0, counts[0]), q.slice(counts[0])],
      object: numbers(poses[k], 3, `object_poses[${k}]`).slice(),
    });
  });
  const last = times[times.length - 1];
  // time_from_start is whole nanoseconds; the duration is the last sample's time.
  if (!finite(doc.duration) || Math.abs(doc.duration - last) > 1e-6) {
    fail('duration', `must be the last point's time, ${last} s (got ${JSON.stringify(doc.duration)})`);
  }

  if (!Array.isArray(doc.segments) || doc.segments.length === 0) fail('segments', 'must be a non-empty array');
  let next = 0;
  const segments = doc.segments.map((seg, s) => {
    const path = `segments[${s}]`;
    if (!segmentKinds.has(seg?.kind)) fail(`${path}.kind`, `unknown kind ${JSON.stringify(seg?.kind)}`);
    const first = index(seg.first_point, points.length, `${path}.first_point`);
    const lastPoint = index(seg.last_point, points.length, `${path}.last_point`);
    if (lastPoint < first) fail(`${path}.last_point`, `must not come before first_point (${first})`);
    // Segments follow each other; neighbours may share their boundary sample.
    if (first < next - 1 || first > next) {
      fail(`${path}.first_point`, `must follow the previous segment's last point (got ${first})`);
    }
    next = lastPoint + 1;
    return {
      kind: seg.kind,
      arm: seg.arm,
      pairing: seg.pairing,
      start: times[first],
      end: times[lastPoint],
      times: times.slice(first, lastPoint + 1),
      waypoints: waypoints.slice(first, lastPoint + 1),
    };
  });
  if (next !== points.length) fail('segments', `must end at the last point (${points.length - 1})`);

  const grips = (Array.isArray(doc.events) ? doc.events : []).map((e, i) => {
    const path = `events[${i}]`;
    if (!finite(e?.time)) fail(`${path}.time`, 'must be a number');
    if (e.type !== 'grasp' && e.type !== 'release') fail(`${path}.type`, 'must be "grasp" or "release"');
    return { time: e.time, arm: e.arm, type: e.type, graspPoint: e.grasp_point };
  });

  const timeline = timedTimeline(scene, segments, last);
  // The marks sit on the trajectory's grip times: the nearest grip within a sample and a half.
  const tolerance = 1.5 / doc.rate_hz;
  for (const event of timeline.events) {
    if (event.kind === 'start' || event.kind === 'goal') continue;
    let best = null;
    for (const g of grips) {
      if (Math.abs(g.time - event.time) <= tolerance &&
          (best === null || Math.abs(g.time - event.time) < Math.abs(best - event.time))) best = g.time;
    }
    if (best !== null) event.time = best;
  }
  return { ...timeline, clock: 'trajectory', rateHz: doc.rate_hz, samples: points.length, grips };
}

/** The line shown by the plot: "12.34 s at 100 Hz (1235 samples, 6 grip events)". */
export function trajectorySummary(timeline) {
  const n = timeline.grips.length;
  return `${timeline.duration.toFixed(2)} s at ${timeline.rateHz} Hz ` +
    `(${timeline.samples} samples, ${n} grip event${n === 1 ? '' : 's'})`;
}

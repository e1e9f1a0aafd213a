// A plan laid out in time for the player: every waypoint gets a time, the events (grasp, ungrasp,
// regrasp, swap) are derived from the segments as the SVG filmstrip does (core/src/render_svg.cpp,
// docs/cli.md "render"), and the bar's trace is sampled along its travel.
//
// Time: a step between two waypoints lasts as long as its slowest joint needs at the arm's
// max_velocity (rad/s), so the animation runs at the arms' top speed; acceleration is left out.
// A step in which no joint moves takes no time (nothing moves: in a transfer the arms hold the bar).

import { barEnds, forwardKinematics } from './kinematics.js';
import { armLabel } from './scene.js';

export const traceOutlines = 30;  // bar outlines over the whole plan, as in the SVG filmstrip

function stepTime(scene, a, b) {
  let t = 0;
  for (let i = 0; i < 2; ++i) {
    const v = scene.arms[i].velocity;
    for (let k = 0; k < a.arms[i].length; ++k) {
      t = Math.max(t, Math.abs(b.arms[i][k] - a.arms[i][k]) / v[k]);
    }
  }
  return Number.isFinite(t) ? t : 0;
}

function barTravel(scene, a, b) {
  const [a0, a1] = barEnds(scene.object.length, a);
  const [b0, b1] = barEnds(scene.object.length, b);
  return Math.max(Math.hypot(b0[0] - a0[0], b0[1] - a0[1]), Math.hypot(b1[0] - a1[0], b1[1] - a1[1]));
}

/** Events of the segments, in order: {kind, label, time, segment}; start and goal included. */
function deriveEvents(scene, segments) {
  const events = [];
  const add = (s, atEnd, kind, label) => {
    const seg = segments[s];
    events.push({ kind, label, time: atEnd ? seg.end : seg.start, segment: s });
  };
  const used = segments.map((seg, s) => s).filter((s) => segments[s].times.length > 0);
  if (used.length === 0) return events;
  const first = used[0];
  const last = used[used.length - 1];
  add(first, false, 'start', 'start');
  let held = null;  // pairing of the last transfer
  let previous = null;
  for (const s of used) {
    const seg = segments[s];
    if (seg.kind === 'transfer') {
      if (!held) add(s, false, 'grasp', 'grasp');
      else if (previous === 'two_arm_transit') {
        const same = seg.pairing && seg.pairing[0] === held[0] && seg.pairing[1] === held[1];
        add(s, false, same ? 'regrasp' : 'swap', same ? 'regrasp' : 'swap');
      }
      held = seg.pairing ?? [0, 1];
    } else if (seg.kind === 'two_arm_transit') {
      if (previous === 'transfer') add(s, false, 'ungrasp', 'ungrasp');
    } else if (seg.kind === 'one_arm_transit') {
      const name = seg.arm === 0 || seg.arm === 1 ? armLabel(scene, seg.arm) : 'arm ?';
      add(s, false, 'ungrasp', `${name} ungrasps`);
      add(s, true, 'regrasp', `${name} regrasps`);
    }
    previous = seg.kind;
  }
  add(last, true, 'goal', 'goal');
  return events;
}

/**
 * The plan (a parsed dualarm-plan/1 document whose waypoints fit the scene) laid out in time.
 * `scene` is drawable()'s output. Returns {duration, segments: [{kind, arm, pairing, start, end,
 * times, waypoints}], events, trace: [{time, bar: [A, B]}]}.
 */
export function planTimeline(scene, plan) {
  let t = 0;
  const segments = (plan.segments ?? []).map((segment) => {
    const waypoints = segment.waypoints ?? [];
    const times = [];
    waypoints.forEach((w, i) => {
      if (i > 0) t += stepTime(scene, waypoints[i - 1], w);
      times.push(t);
    });
    return {
      kind: segment.kind,
      arm: segment.arm,
      pairing: segment.pairing,
      start: times.length ? times[0] : t,
      end: t,
      times,
      waypoints,
    };
  });
  return timedTimeline(scene, segments, t);
}

/**
 * A timeline from segments already timed ({kind, arm, pairing, start, end, times, waypoints}, times
 * ascending): its events and the bar's trace, as planTimeline lays them out. The trajectory's
 * timeline (web/trajectory.js) is built this way from the trajectory's samples.
 */
export function timedTimeline(scene, segments, duration) {
  return { duration, segments, events: deriveEvents(scene, segments), trace: barTrace(scene, segments) };
}

// Bar outlines at regular intervals of the bar's own travel.
function barTrace(scene, segments) {
  let total = 0;
  for (const seg of segments) {
    for (let i = 0; i + 1 < seg.waypoints.length; ++i) total += barTravel(scene, seg.waypoints[i].object, seg.waypoints[i + 1].object);
  }
  const marks = [];
  if (!(total > 0) || !Number.isFinite(total)) return marks;
  const interval = total / traceOutlines;
  const slack = 1e-9 * total;
  let travelled = 0;
  let k = 0;
  for (const seg of segments) {
    const w = seg.waypoints;
    for (let i = 0; i + 1 < w.length; ++i) {
      const len = barTravel(scene, w[i].object, w[i + 1].object);
      if (!(len > 0)) continue;
      while (k <= traceOutlines && k * interval <= travelled + len + slack) {
        const f = Math.min(1, Math.max(0, (k * interval - travelled) / len));
        const pose = lerpNumbers(w[i].object, w[i + 1].object, f);
        marks.push({ time: seg.times[i] + f * (seg.times[i + 1] - seg.times[i]), bar: barEnds(scene.object.length, pose) });
        ++k;
      }
      travelled += len;
    }
  }
  return marks;
}

function lerpNumbers(a, b, f) {
  return a.map((v, k) => v + f * (b[k] - v));
}

/** The segment index at time t: the first whose end reaches t (the last one past the end). */
export function segmentAt(timeline, t) {
  const { segments } = timeline;
  for (let s = 0; s < segments.length; ++s) {
    if (segments[s].times.length > 0 && t <= segments[s].end) return s;
  }
  for (let s = segments.length - 1; s >= 0; --s) if (segments[s].times.length > 0) return s;
  return -1;
}

/**
 * The configuration at time t, moving linearly between waypoints: {object, arms, segment} (the
 * index of the segment it lies in), or null for a plan without waypoints.
 */
export function configAt(timeline, t) {
  const s = segmentAt(timeline, t);
  if (s < 0) return null;
  const { times, waypoints } = timeline.segments[s];
  const clamped = Math.min(Math.max(t, times[0]), times[times.length - 1]);
  // The last step that starts at or before t.
  let lo = 0;
  let hi = times.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= clamped) lo = mid;
    else hi = mid;
  }
  if (hi === lo || times[hi] <= times[lo]) {
    const w = waypoints[times[hi] <= clamped ? hi : lo];
    return { object: w.object.slice(), arms: w.arms.map((q) => q.slice()), segment: s };
  }
  const f = (clamped - times[lo]) / (times[hi] - times[lo]);
  const a = waypoints[lo];
  const b = waypoints[hi];
  return {
    object: lerpNumbers(a.object, b.object, f),
    arms: a.arms.map((q, i) => (q.length === b.arms[i].length ? lerpNumbers(q, b.arms[i], f) : q.slice())),
    segment: s,
  };
}

/** The grasp points held at a configuration of segment s: [{arm, grasp}] (grasp: 0 or 1). */
export function heldGrasps(timeline, s) {
  const seg = timeline.segments[s];
  if (!seg || !seg.pairing) return [];
  if (seg.kind === 'transfer') return [{ arm: 0, grasp: seg.pairing[0] }, { arm: 1, grasp: seg.pairing[1] }];
  if (seg.kind === 'one_arm_transit' && (seg.arm === 0 || seg.arm === 1)) {
    const other = 1 - seg.arm;
    return [{ arm: other, grasp: seg.pairing[other] }];
  }
  return [];
}

/** The event labels the SVG filmstrip captions its event panels with, events at one time merged. */
export function eventLabels(timeline) {
  const labels = [];
  let lastTime = null;
  for (const e of timeline.events) {
    if (labels.length && e.time === lastTime) labels[labels.length - 1] += `, ${e.label}`;
    else labels.push(e.label);
    lastTime = e.time;
  }
  return labels;
}

/** Distinct times of the events (start and goal included), ascending. */
export function eventTimes(timeline) {
  return [...new Set(timeline.events.map((e) => e.time))].sort((a, b) => a - b);
}

/** The first event time after t (beyond a small tolerance), or the end. */
export function nextEventTime(timeline, t) {
  const eps = 1e-9 * Math.max(1, timeline.duration);
  return eventTimes(timeline).find((e) => e > t + eps) ?? timeline.duration;
}

/** The last event time before t (beyond a small tolerance), or 0. */
export function previousEventTime(timeline, t) {
  const eps = 1e-9 * Math.max(1, timeline.duration);
  const before = eventTimes(timeline).filter((e) => e < t - eps);
  return before.length ? before[before.length - 1] : 0;
}

/** Joint points of both arms and the bar's ends at a configuration. */
export function bodiesAt(scene, config) {
  return {
    arms: scene.arms.map((arm, i) => forwardKinematics(arm.base, arm.links, config.arms[i])),
    bar: barEnds(scene.object.length, config.object),
  };
}

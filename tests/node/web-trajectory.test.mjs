// The trajectory's timeline (web/trajectory.js): the player's clock is the trajectory's, the
// configuration at a time is interpolated between the two samples around it, the event marks sit
// at the grip times, and a document that does not fit the scene is refused with its path named;
// on figure-2's trajectory from the module, every sample reads as its CSV row.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import { drawable, newScene } from '../../web/scene.js';
import { configAt, heldGrasps, nextEventTime, segmentAt } from '../../web/timeline.js';
import { pointTime, trajectorySummary, trajectoryTimeline } from '../../web/trajectory.js';
import { loadModule, readRepoFile } from './support.mjs';

const close = (a, b, tol = 1e-12) => assert.ok(Math.abs(a - b) <= tol, `${a} != ${b}`);

const scene = drawable(newScene());
const rate = 10;

// A hand-made document at 10 Hz: a two-arm transit (points 0-2), a transfer (2-5), a two-arm
// transit (5-7); neighbours share their boundary sample. Only the layout matters here.
function handDoc({ disjoint = false } = {}) {
  const n = disjoint ? 9 : 8;
  const points = [];
  const poses = [];
  for (let k = 0; k < n; ++k) {
    const t = k / rate;
    points.push({
      positions: [k, 10 * k, -k, 0.5 * k],
      velocities: [0, 0, 0, 0],
      accelerations: [0, 0, 0, 0],
      time_from_start: { sec: Math.floor(t), nanosec: Math.round((t - Math.floor(t)) * 1e9) },
    });
    poses.push([3 + 0.1 * k, 3, 0.01 * k]);
  }
  const bounds = disjoint ? [[0, 2], [3, 5], [6, 8]] : [[0, 2], [2, 5], [5, 7]];
  const kinds = ['two_arm_transit', 'transfer', 'two_arm_transit'];
  const grasp = bounds[1][0] / rate;
  const release = bounds[1][1] / rate;
  return {
    format: 'dualarm-trajectory/1',
    scene: 'new scene',
    rate_hz: rate,
    duration: (n - 1) / rate,
    joint_names: ['left_joint1', 'left_joint2', 'right_joint1', 'right_joint2'],
    points,
    object_poses: poses,
    events: [
      { time: grasp, sample: bounds[1][0], arm: 0, arm_name: 'left', type: 'grasp', grasp_point: 0 },
      { time: grasp, sample: bounds[1][0], arm: 1, arm_name: 'right', type: 'grasp', grasp_point: 1 },
      { time: release, sample: bounds[1][1], arm: 0, arm_name: 'left', type: 'release', grasp_point: 0 },
      { time: release, sample: bounds[1][1], arm: 1, arm_name: 'right', type: 'release', grasp_point: 1 },
    ],
    segments: bounds.map(([first, last], index) => ({
      index, kind: kinds[index], pairing: [0, 1], arm: -1,
      start_time: first / rate, end_time: last / rate, first_point: first, last_point: last,
    })),
  };
}

test('time_from_start is read as seconds', () => {
  assert.equal(pointTime({ time_from_start: { sec: 2, nanosec: 500_000_000 } }), 2.5);
  assert.throws(() => pointTime({ time_from_start: { sec: 1, nanosec: 1e9 } }),
    /^Error: trajectory: point\.time_from_start: must be \{sec, nanosec\}/);
  assert.throws(() => pointTime({ time_from_start: { sec: 1.5, nanosec: 0 } }), /time_from_start/);
});

test('the timeline runs on the trajectory\'s clock: its duration, the segments\' sample times', () => {
  const doc = handDoc();
  const timeline = trajectoryTimeline(scene, doc);
  assert.equal(timeline.clock, 'trajectory');
  assert.equal(timeline.duration, doc.duration);
  assert.equal(timeline.rateHz, 10);
  assert.equal(timeline.samples, 8);
  assert.deepEqual(timeline.segments.map((s) => [s.kind, s.start, s.end, s.times.length]), [
    ['two_arm_transit', 0, 0.2, 3], ['transfer', 0.2, 0.5, 4], ['two_arm_transit', 0.5, 0.7, 3],
  ]);
  assert.equal(trajectorySummary(timeline), '0.70 s at 10 Hz (8 samples, 4 grip events)');
});

test('the configuration at t is interpolated between the two samples around it', () => {
  const timeline = trajectoryTimeline(scene, handDoc());
  // At a sample: its positions (arm 0's joints first) and its object pose, exactly.
  const at3 = configAt(timeline, 0.3);
  assert.deepEqual(at3.arms, [[3, 30], [-3, 1.5]]);
  assert.deepEqual(at3.object, [3 + 0.1 * 3, 3, 0.01 * 3]);
  assert.equal(at3.segment, 1);
  // A quarter of the way from sample 3 to sample 4.
  const between = configAt(timeline, 0.325);
  close(between.arms[0][0], 3.25, 1e-9);
  close(between.arms[0][1], 32.5, 1e-9);
  close(between.arms[1][0], -3.25, 1e-9);
  close(between.object[0], 3.325, 1e-9);
  close(between.object[2], 0.0325, 1e-9);
  assert.deepEqual(configAt(timeline, 99).arms, [[7, 70], [-7, 3.5]], 'past the end: the last sample');
  assert.equal(segmentAt(timeline, 0.6), 2);
  assert.deepEqual(heldGrasps(timeline, 1), [{ arm: 0, grasp: 0 }, { arm: 1, grasp: 1 }]);
});

test('the event marks sit at the trajectory\'s grip times, also when segments do not share samples', () => {
  for (const disjoint of [false, true]) {
    const doc = handDoc({ disjoint });
    const timeline = trajectoryTimeline(scene, doc);
    const grips = doc.events.map((e) => e.time);
    const marks = timeline.events.filter((e) => e.kind !== 'start' && e.kind !== 'goal');
    assert.deepEqual(marks.map((e) => e.kind), ['grasp', 'ungrasp']);
    for (const mark of marks) assert.ok(grips.includes(mark.time), `${mark.kind} at ${mark.time}`);
    assert.equal(nextEventTime(timeline, 0), doc.events[0].time);
    assert.deepEqual(timeline.grips.map((g) => g.type), ['grasp', 'grasp', 'release', 'release']);
  }
});

test('a document that does not fit is refused with what is wrong', () => {
  const cases = [
    [(d) => { d.format = 'dualarm-plan/1'; }, /^trajectory: format: must be 'dualarm-trajectory\/1'/],
    [(d) => { d.points = []; }, /^trajectory: points: must be a non-empty array/],
    [(d) => { d.points[3].positions.pop(); }, /^trajectory: points\[3\]\.positions: must be 4 finite numbers \(got 3\)/],
    [(d) => { d.points[2].positions[0] = null; }, /^trajectory: points\[2\]\.positions: must be 4 finite numbers/],
    [(d) => { d.points[4].time_from_start = { sec: 0, nanosec: 300_000_000 }; },
      /^trajectory: points\[4\]\.time_from_start: times must increase strictly/],
    [(d) => { d.object_poses.pop(); }, /^trajectory: object_poses: must hold one pose per point \(8\)/],
    [(d) => { d.object_poses[1] = [1, 2]; }, /^trajectory: object_poses\[1\]: must be 3 finite numbers/],
    [(d) => { d.duration = 9; }, /^trajectory: duration: must be the last point's time, 0\.7 s \(got 9\)/],
    [(d) => { d.rate_hz = 0; }, /^trajectory: rate_hz: must be a positive number/],
    [(d) => { d.segments[1].kind = 'jump'; }, /^trajectory: segments\[1\]\.kind: unknown kind "jump"/],
    [(d) => { d.segments[1].first_point = 4; }, /^trajectory: segments\[1\]\.first_point: must follow/],
    [(d) => { d.segments[2].last_point = 8; }, /^trajectory: segments\[2\]\.last_point: must be an integer from 0 to 7/],
    [(d) => { d.segments[2].last_point = 6; }, /^trajectory: segments: must end at the last point \(7\)/],
    [(d) => { d.events[0].type = 'open'; }, /^trajectory: events\[0\]\.type: must be "grasp" or "release"/],
  ];
  for (const [spoil, message] of cases) {
    const doc = handDoc();
    spoil(doc);
    assert.throws(() => trajectoryTimeline(scene, doc), (error) => message.test(error.message),
      message.source);
  }
});

test('figure-2\'s trajectory from the module: the timeline reads every sample as the CSV has it', async () => {
  const api = await loadModule();
  const figure = readRepoFile('scenes/figure-2.json');
  const planText = api.plan(figure, { grid: [128, 128, 120] });
  assert.equal(JSON.parse(planText).status, 'solved');
  const doc = JSON.parse(api.exportTrajectory(figure, planText, { format: 'json' }));
  const csv = api.exportTrajectory(figure, planText, { format: 'csv' }).trimEnd().split('\n');
  const timeline = trajectoryTimeline(drawable(JSON.parse(figure)), doc);
  assert.equal(timeline.duration, doc.duration);
  assert.equal(timeline.samples, doc.points.length);
  assert.equal(csv.length, doc.points.length + 1);
  const width = doc.points[0].positions.length;
  // At each sample's time the drawn configuration is that CSV row: time, the joints, the grips.
  for (let k = 0; k < doc.points.length; ++k) {
    const row = csv[k + 1].split(',').map(Number);
    const t = pointTime(doc.points[k]);
    close(row[0], t, 1e-9);
    const config = configAt(timeline, t);
    const q = [...config.arms[0], ...config.arms[1]];
    assert.equal(q.length, width);
    q.forEach((x, j) => close(x, row[1 + j], 1e-9));
    assert.deepEqual(config.object, doc.object_poses[k]);
  }
  // The marks sit on grip times; the transfers hold both grasp points.
  const grips = new Set(doc.events.map((e) => e.time));
  const marks = timeline.events.filter((e) => e.kind !== 'start' && e.kind !== 'goal');
  assert.ok(marks.length >= 4, `${marks.length} marks`);
  for (const mark of marks) assert.ok(grips.has(mark.time), `${mark.kind} at ${mark.time}`);
  timeline.segments.forEach((seg, s) => {
    if (seg.kind === 'transfer') assert.equal(heldGrasps(timeline, s).length, 2);
  });
});

// The player's timeline (web/timeline.js): waypoint times from the arms' velocities, the events
// the SVG filmstrip derives (checked against the core's renderSvg captions), interpolation between
// waypoints, the grasps held, stepping between events and the bar's trace.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import { drawable, newScene, sceneToText } from '../../web/scene.js';
import {
  configAt, eventLabels, heldGrasps, nextEventTime, planTimeline, previousEventTime, segmentAt,
  traceOutlines,
} from '../../web/timeline.js';
import { loadModule, readRepoFile } from './support.mjs';

const close = (a, b, tol = 1e-9) => assert.ok(Math.abs(a - b) <= tol, `${a} != ${b}`);

/** The captions of the event panels of an SVG filmstrip, in order (panels between events left out). */
function svgEventLabels(svg) {
  const unescape = (s) => s.replace(/&apos;/g, "'").replace(/&quot;/g, '"').replace(/&lt;/g, '<')
    .replace(/&gt;/g, '>').replace(/&amp;/g, '&');
  const captions = [...svg.matchAll(/<text[^>]*class="label"[^>]*>\([a-z]+\) ([^<]*)<\/text>/g)]
    .map((m) => unescape(m[1]));
  const between = /^(transfer|two-arm transit|one-arm transit of .*)$/;
  return captions.filter((c) => !between.test(c));
}

// The new scene, with its arms' joints at known speeds, and a plan made by hand: every kind of
// segment and every event. Only the numbers matter here; the plan need not be collision-free.
const scene = newScene();
scene.arms[0].max_velocity = [1, 1];
scene.arms[1].max_velocity = [2, 0.5];
const sceneText = sceneToText(scene);
const w = (a, b, object = [3, 3, 0]) => ({ arms: [a, b], object });
const handPlan = {
  format: 'dualarm-plan/1', scene: 'new scene', planner: 'planner1', status: 'solved', message: '',
  seed: 1, stats: { time_ms: 1, regrasps: 3 },
  segments: [
    { kind: 'two_arm_transit', waypoints: [w([0, 0], [0, 0]), w([1, 0], [0, 0])] },            // 1 s
    { kind: 'transfer', pairing: [0, 1], waypoints: [w([1, 0], [0, 0]), w([1, 2], [0, 0], [4, 3, 0])] }, // 2 s
    { kind: 'two_arm_transit', waypoints: [w([1, 2], [0, 0], [4, 3, 0]), w([1, 2], [0, 1], [4, 3, 0])] }, // 2 s (0.5 rad/s)
    { kind: 'transfer', pairing: [1, 0], waypoints: [w([1, 2], [0, 1], [4, 3, 0]), w([1, 2], [2, 1], [5, 3, 0])] }, // 1 s
    { kind: 'one_arm_transit', arm: 0, pairing: [1, 0], waypoints: [w([1, 2], [2, 1], [5, 3, 0]), w([0, 2], [2, 1], [5, 3, 0]), w([1, 2], [2, 1], [5, 3, 0])] }, // 2 s
    { kind: 'transfer', pairing: [1, 0], waypoints: [w([1, 2], [2, 1], [5, 3, 0]), w([1, 3], [2, 1], [6, 3, 0])] }, // 1 s
    { kind: 'two_arm_transit', waypoints: [w([1, 3], [2, 1], [6, 3, 0]), w([1, 3], [3, 1], [6, 3, 0])] }, // 0.5 s
    { kind: 'transfer', pairing: [1, 0], waypoints: [w([1, 3], [3, 1], [6, 3, 0]), w([1, 3], [3, 1], [6, 3, 0]), w([2, 3], [3, 1], [7, 3, 0])] }, // 0 s then 1 s
    { kind: 'two_arm_transit', waypoints: [w([2, 3], [3, 1], [7, 3, 0]), w([2, 3], [3, 1], [7, 3, 0])] },  // 0 s
  ],
};

test('waypoints are timed by the slowest joint at the arms\' max_velocity', () => {
  const timeline = planTimeline(drawable(scene), handPlan);
  assert.deepEqual(timeline.segments.map((s) => [s.start, s.end]), [
    [0, 1], [1, 3], [3, 5], [5, 6], [6, 8], [8, 9], [9, 9.5], [9.5, 10.5], [10.5, 10.5],
  ]);
  assert.equal(timeline.duration, 10.5);
  assert.deepEqual(timeline.segments[7].times, [9.5, 9.5, 10.5], 'a step where nothing moves takes no time');
});

test('events are derived from the segments as the filmstrip does', () => {
  const timeline = planTimeline(drawable(scene), handPlan);
  assert.deepEqual(timeline.events.map((e) => [e.kind, e.label, e.time]), [
    ['start', 'start', 0],
    ['grasp', 'grasp', 1],
    ['ungrasp', 'ungrasp', 3],
    ['swap', 'swap', 5],
    ['ungrasp', "arm 'left' ungrasps", 6],
    ['regrasp', "arm 'left' regrasps", 8],
    ['ungrasp', 'ungrasp', 9],
    ['regrasp', 'regrasp', 9.5],
    ['ungrasp', 'ungrasp', 10.5],
    ['goal', 'goal', 10.5],
  ]);
  assert.equal(eventLabels(timeline).at(-1), 'ungrasp, goal', 'events at one time share a caption');
});

test('the event captions are the SVG filmstrip\'s, on the hand-made plan and on figure-2\'s plan', async () => {
  const api = await loadModule();
  const handTimeline = planTimeline(drawable(scene), handPlan);
  assert.deepEqual(eventLabels(handTimeline), svgEventLabels(api.renderSvg(sceneText, JSON.stringify(handPlan))));

  const figure = readRepoFile('scenes/figure-2.json');
  const planText = api.plan(figure, { grid: [128, 128, 120] });
  const plan = JSON.parse(planText);
  assert.equal(plan.status, 'solved', plan.message);
  const timeline = planTimeline(drawable(JSON.parse(figure)), plan);
  const labels = eventLabels(timeline);
  assert.deepEqual(labels, svgEventLabels(api.renderSvg(figure, planText)));
  assert.ok(labels.includes('swap') && labels.includes('grasp'), labels.join(' | '));
});

test('the configuration moves linearly between waypoints and holds at the ends', () => {
  const timeline = planTimeline(drawable(scene), handPlan);
  const at = (t) => configAt(timeline, t);
  assert.deepEqual(at(0).arms, [[0, 0], [0, 0]]);
  const half = at(0.5);
  close(half.arms[0][0], 0.5);
  assert.equal(half.segment, 0);
  const transfer = at(2);  // halfway through the first transfer
  close(transfer.arms[0][1], 1);
  close(transfer.object[0], 3.5);
  assert.equal(transfer.segment, 1);
  assert.deepEqual(at(-5).arms, at(0).arms, 'before the start: the start');
  assert.deepEqual(at(99).object, [7, 3, 0], 'after the end: the goal');
  assert.equal(segmentAt(timeline, 7), 4);
  const oneArm = at(7);  // the middle waypoint of the one-arm transit
  close(oneArm.arms[0][0], 0);
});

test('the grasps held: both in a transfer, the other arm\'s in a one-arm transit, none in between', () => {
  const timeline = planTimeline(drawable(scene), handPlan);
  assert.deepEqual(heldGrasps(timeline, 0), []);
  assert.deepEqual(heldGrasps(timeline, 1), [{ arm: 0, grasp: 0 }, { arm: 1, grasp: 1 }]);
  assert.deepEqual(heldGrasps(timeline, 3), [{ arm: 0, grasp: 1 }, { arm: 1, grasp: 0 }]);
  assert.deepEqual(heldGrasps(timeline, 4), [{ arm: 1, grasp: 0 }]);
});

test('stepping goes from event to event, start and goal included', () => {
  const timeline = planTimeline(drawable(scene), handPlan);
  const forward = [];
  for (let t = 0; t < timeline.duration;) {
    t = nextEventTime(timeline, t);
    forward.push(t);
  }
  assert.deepEqual(forward, [1, 3, 5, 6, 8, 9, 9.5, 10.5]);
  assert.equal(previousEventTime(timeline, 5.5), 5);
  assert.equal(previousEventTime(timeline, 5), 3, 'from an event, the one before');
  assert.equal(previousEventTime(timeline, 0), 0);
  assert.equal(nextEventTime(timeline, timeline.duration), timeline.duration);
});

test('the bar\'s trace is sampled along its travel, in time order', () => {
  const timeline = planTimeline(drawable(scene), handPlan);
  const { trace } = timeline;
  assert.equal(trace.length, traceOutlines + 1);
  for (let i = 1; i < trace.length; ++i) assert.ok(trace[i].time >= trace[i - 1].time);
  close(trace[0].time, 1);  // the bar first moves in the first transfer
  close(trace.at(-1).time, 10.5);
  const none = planTimeline(drawable(scene), { ...handPlan, segments: [handPlan.segments[0]] });
  assert.deepEqual(none.trace, [], 'a bar that never moves leaves no trace');
});

test('a plan without segments has an empty timeline', () => {
  const timeline = planTimeline(drawable(scene), { status: 'failed', segments: [] });
  assert.equal(timeline.duration, 0);
  assert.deepEqual(timeline.events, []);
  assert.equal(configAt(timeline, 0), null);
});

// The page's scene document helpers (web/scene.js, web/panel.js's parsing of typed values): the
// new scene is valid and Planner 1 solves it, every bundled scene is drawable with the format's
// defaults, broken documents are not, and the bodies of the core's collision messages are found.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import { typedLimit, typedNumber } from '../../web/panel.js';
import {
  collidingBodies, drawable, isCollisionMessage, newErrors, newScene, sceneToText,
} from '../../web/scene.js';
import { bundledScenes, loadModule } from './support.mjs';

test('a new scene is valid and Planner 1 solves it', async () => {
  const api = await loadModule();
  const text = sceneToText(newScene());
  const report = JSON.parse(api.validateScene(text));
  assert.deepEqual(report.errors, []);
  assert.deepEqual(report.warnings, []);
  const plan = JSON.parse(api.plan(text, { grid: [64, 64, 60] }));
  assert.equal(plan.status, 'solved', plan.message);
  assert.notEqual(newScene(), newScene(), 'each call gives a fresh document to edit');
});

test('an edited document is written as indented JSON with a final newline', () => {
  const doc = { format: 'dualarm-scene/1', obstacles: [{ polygon: [[0, 1]] }] };
  const text = sceneToText(doc);
  assert.equal(text, `${JSON.stringify(doc, null, 2)}\n`);
  assert.deepEqual(JSON.parse(text), doc);
});

test('every bundled scene is drawable, with the defaults the core fills in', async () => {
  const api = await loadModule();
  for (const { file, text } of bundledScenes()) {
    const scene = drawable(JSON.parse(text));
    assert.ok(scene, file);
    const core = JSON.parse(api.describeScene(text)).scene;
    assert.equal(scene.name, core.name, file);
    assert.equal(scene.armsLayer, core.arms_layer, file);
    assert.equal(scene.object.radius, core.object.radius, file);
    assert.deepEqual(scene.object.grasp, core.object.grasp_points, file);
    scene.arms.forEach((arm, i) => {
      assert.equal(arm.name, core.arms[i].name, `${file} arm ${i}`);
      assert.equal(arm.radius, core.arms[i].radius, `${file} arm ${i}`);
      assert.deepEqual(arm.velocity, core.arms[i].max_velocity, `${file} arm ${i}`);
      assert.deepEqual(arm.limits, core.arms[i].joint_limits, `${file} arm ${i}`);
    });
  }
});

test('a document without what a drawing needs is not drawable', () => {
  const good = newScene();
  assert.ok(drawable(good));
  const broken = [
    null,
    [],
    { ...good, workspace: { min: [0, 0], max: [0, 5] } },
    { ...good, arms: [good.arms[0]] },
    { ...good, arms: [{ ...good.arms[0], links: [1, 'x'] }, good.arms[1]] },
    { ...good, object: {} },
    { ...good, start: { object: [1, 2], arms: good.start.arms } },
    { ...good, goal: { object: [1, 2, 0], arms: [[1, 2, 3], [1, 2]] } },
  ];
  for (const doc of broken) assert.equal(drawable(doc), null, JSON.stringify(doc)?.slice(0, 80));
  const odd = drawable({ ...good, obstacles: [{ polygon: 'none' }, { name: 'ok', polygon: [[0, 0], [1, 0], [0, 1]] }] });
  assert.equal(odd.obstacles[0].polygon, null, 'a malformed obstacle is left out of the drawing');
  assert.equal(odd.obstacles[1].name, 'ok');
});

test('the bodies named by the core\'s collision messages are found, both configurations', async () => {
  const api = await loadModule();
  const doc = newScene();
  // The block over the bar's start, and the goal's bar through the wall.
  doc.obstacles[0].polygon = [[2.5, 2.8], [3.5, 2.8], [3.5, 3.2], [2.5, 3.2]];
  doc.goal.object = [9.5, 5.5, 0];
  const report = JSON.parse(api.validateScene(sceneToText(doc)));
  assert.deepEqual(report.errors, ["start: bar and obstacle 'block' collide", 'goal: bar and wall collide']);
  assert.deepEqual(collidingBodies(drawable(doc), report.errors), [
    { config: 'start', kind: 'bar' }, { config: 'start', kind: 'obstacle', index: 0 },
    { config: 'goal', kind: 'bar' }, { config: 'goal', kind: 'wall' },
  ]);
});

test('links of arms and unnamed or oddly named obstacles are told apart in messages', () => {
  const doc = newScene();
  doc.arms[1].name = 'right and left';
  doc.obstacles = [{ polygon: [[0, 0], [1, 0], [0, 1]] }, { name: 'a and b', polygon: [[0, 0], [1, 0], [0, 1]] }];
  const scene = drawable(doc);
  assert.deepEqual(collidingBodies(scene, ["goal: arm 'left' link 2 and arm 'right and left' link 1 collide"]), [
    { config: 'goal', kind: 'link', arm: 0, link: 1 }, { config: 'goal', kind: 'link', arm: 1, link: 0 },
  ]);
  assert.deepEqual(collidingBodies(scene, ["start: bar and obstacle 'a and b' collide"]), [
    { config: 'start', kind: 'bar' }, { config: 'start', kind: 'obstacle', index: 1 },
  ]);
  assert.deepEqual(collidingBodies(scene, ['scene.start: obstacle 1 and bar collide']), [
    { config: 'start', kind: 'obstacle', index: 0 }, { config: 'start', kind: 'bar' },
  ]);
  assert.deepEqual(collidingBodies(scene, ['arms[0].links[0]: link length must be > 0 (got -1)',
    "start: bar and obstacle 'nowhere' collide"]), []);
});

test('an edit\'s new errors are those the scene did not have, collisions left out', () => {
  const before = ['a: old problem'];
  const after = ['a: old problem', 'b: new problem', "start: bar and obstacle 'x' collide"];
  assert.deepEqual(newErrors(before, after), ['b: new problem']);
  assert.equal(isCollisionMessage("goal: bar and wall collide"), true);
  assert.equal(isCollisionMessage('goal.arms[0][1]: joint 2 of arm \'left\' is 4, outside its limits [0, 3]'), false);
});

test('typed values: numbers become numbers, anything else goes to the core as typed', () => {
  assert.equal(typedNumber(' 2.5 '), 2.5);
  assert.equal(typedNumber('-1e-3'), -0.001);
  assert.equal(typedNumber('.5'), 0.5);
  assert.equal(typedNumber('abc'), 'abc');
  assert.equal(typedNumber(''), '');
  assert.equal(typedNumber('1e400'), '1e400', 'not finite: left for the core to refuse');
  assert.equal(typedNumber('0x10'), '0x10');
  assert.equal(typedLimit(''), null);
  assert.deepEqual(typedLimit('-1.5 1.5'), [-1.5, 1.5]);
  assert.deepEqual(typedLimit('0, 3.14'), [0, 3.14]);
  assert.equal(typedLimit('1 2 3'), '1 2 3');
});

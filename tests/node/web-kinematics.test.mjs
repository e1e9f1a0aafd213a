// The page's kinematics (web/kinematics.js): forward kinematics and the bar's points agree with the
// core's (describeScene) on every bundled scene, and inverse kinematics puts the effector on the
// target, keeps the elbow posture asked for, keeps a 3-link arm's last link and moves continuously.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import {
  barEnds, elbowOf, flipElbow, forwardKinematics, graspPoint, nearestTurn, solveIk,
} from '../../web/kinematics.js';
import { drawable } from '../../web/scene.js';
import { bundledScenes, loadModule } from './support.mjs';

const near = (a, b, tol, what) => {
  assert.ok(Math.hypot(a[0] - b[0], a[1] - b[1]) <= tol, `${what}: ${a} != ${b}`);
};

test('joint points, bar ends and grasp points are the core\'s on every bundled scene', async () => {
  const api = await loadModule();
  for (const { file, text } of bundledScenes()) {
    const described = JSON.parse(api.describeScene(text));
    const scene = drawable(JSON.parse(text));
    assert.ok(scene, `${file} is drawable`);
    for (const which of ['start', 'goal']) {
      const config = scene[which];
      scene.arms.forEach((arm, i) => {
        const mine = forwardKinematics(arm.base, arm.links, config.arms[i]);
        const core = described[which].arms[i];
        assert.equal(mine.length, core.length, `${file} ${which} arm ${i}`);
        mine.forEach((p, k) => near(p, core[k], 1e-9, `${file} ${which} arm ${i} joint ${k}`));
      });
      barEnds(scene.object.length, config.object).forEach((p, k) => {
        near(p, described[which].bar[k], 1e-9, `${file} ${which} bar end ${k}`);
      });
      scene.object.grasp.forEach((g, k) => {
        near(graspPoint(g, config.object), described[which].grasp_points[k], 1e-9, `${file} grasp ${k}`);
      });
    }
  }
});

test('nearestTurn shifts by whole turns only, to the value nearest the reference', () => {
  assert.equal(nearestTurn(0.5, 0.4), 0.5);
  const shifted = nearestTurn(0.5, 7);
  assert.ok(Math.abs(shifted - (0.5 + 2 * Math.PI)) < 1e-12, `${shifted}`);
  assert.ok(Math.abs(nearestTurn(3, -3) - (3 - 2 * Math.PI)) < 1e-12);
});

test('a 2-link arm reaches a target with either elbow, and keeps the one it has', () => {
  const base = [1, 2];
  const links = [2, 1.5];
  const q = [0.3, 1.1];
  const target = [2.2, 3.9];
  for (const elbow of [1, -1]) {
    const solved = solveIk(base, links, q, target, { elbow });
    const points = forwardKinematics(base, links, solved);
    near(points[2], target, 1e-9, `elbow ${elbow}`);
    assert.equal(elbowOf(solved), elbow);
  }
  assert.equal(elbowOf(solveIk(base, links, q, target)), elbowOf(q), 'the current posture by default');
});

test('a target out of reach stretches the arm towards it', () => {
  const solved = solveIk([0, 0], [1, 1], [0.2, 0.4], [10, 0]);
  const tip = forwardKinematics([0, 0], [1, 1], solved)[2];
  near(tip, [2, 0], 1e-6, 'the farthest point towards the target');
});

test('a 3-link arm keeps its last link\'s absolute angle when its effector is dragged', () => {
  const base = [0, 0];
  const links = [2, 2, 0.5];
  const q = [0.4, 0.9, -0.6];
  const phi3 = q[0] + q[1] + q[2];
  const target = [1.5, 2.5];
  const solved = solveIk(base, links, q, target);
  const points = forwardKinematics(base, links, solved);
  near(points[3], target, 1e-9, 'the effector on the target');
  const after = solved[0] + solved[1] + solved[2];
  assert.ok(Math.abs(nearestTurn(after, phi3) - phi3) < 1e-9, `last link at ${after}, was ${phi3}`);
});

test('flipping the elbow keeps the effector where it is and changes the posture', () => {
  const base = [3.512, 1.258];
  const links = [4.339, 4.339];
  const q = [1.5708, 2.618];
  const flipped = flipElbow(base, links, q);
  near(forwardKinematics(base, links, flipped)[2], forwardKinematics(base, links, q)[2], 1e-9, 'effector');
  assert.equal(elbowOf(flipped), -elbowOf(q));
  const three = [0.2, -0.7, 0.5];
  const flipped3 = flipElbow([0, 0], [1, 1, 0.3], three);
  near(forwardKinematics([0, 0], [1, 1, 0.3], flipped3)[3], forwardKinematics([0, 0], [1, 1, 0.3], three)[3], 1e-9, '3-link effector');
});

test('joints move continuously along a drag, without jumps of a whole turn', () => {
  const base = [0, 0];
  const links = [1, 1];
  // Unreduced angles stay unreduced: the first solution is a whole turn up, as the arm was.
  let q = solveIk(base, links, [6.5, 0.8], [1.2, 0]);
  assert.ok(q[0] > Math.PI && q[0] < 3 * Math.PI, `q1 = ${q[0]}`);
  for (let k = 1; k <= 40; ++k) {
    const a = (2 * Math.PI * k) / 40;
    const next = solveIk(base, links, q, [1.2 * Math.cos(a), 1.2 * Math.sin(a)]);
    assert.ok(Math.abs(next[0] - q[0]) < 0.5 && Math.abs(next[1] - q[1]) < 0.5, `step ${k}: ${q} -> ${next}`);
    q = next;
  }
});

test('a joint with stops is placed inside them when a whole turn allows it', () => {
  const limits = [[5, 7], null];
  const solved = solveIk([0, 0], [1, 1], [0.0, 1.0], [0.5, 1.2], { limits });
  assert.ok(solved[0] >= 5 && solved[0] <= 7, `q1 = ${solved[0]}`);
  near(forwardKinematics([0, 0], [1, 1], solved)[2], [0.5, 1.2], 1e-9, 'effector');
});

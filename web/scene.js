// The scene document as the page edits it: a new scene, the text written for an edited document,
// the numbers drawing needs (with the format's documented defaults), and the bodies that the
// core's collision messages name. Whether a scene is valid is always the core's answer
// (validateScene); nothing here judges a value.

/** A small scene that Planner 1 solves: two 2-link arms above the bar's plane, one block. */
export function newScene() {
  return {
    format: 'dualarm-scene/1',
    name: 'new scene',
    description: '',
    workspace: { min: [0, 0], max: [10, 8] },
    arms_layer: 'above',
    obstacles: [
      { name: 'block', polygon: [[4.2, 3.6], [5.8, 3.6], [5.8, 4.4], [4.2, 4.4]] },
    ],
    arms: [
      { name: 'left', base: [3, 1], links: [3, 3], radius: 0.05 },
      { name: 'right', base: [7, 1], links: [3, 3], radius: 0.05 },
    ],
    object: { length: 2, radius: 0.05 },
    start: { object: [3, 3, 0], arms: [[1.2, 2], [1.9, -2]] },
    goal: { object: [7, 5.5, 0], arms: [[1.2, 2], [1.9, -2]] },
  };
}

/** The text of an edited document (an unedited one keeps its own text). */
export function sceneToText(doc) {
  return `${JSON.stringify(doc, null, 2)}\n`;
}

const isNumber = (v) => typeof v === 'number' && Number.isFinite(v);
const isPoint = (p) => Array.isArray(p) && p.length === 2 && isNumber(p[0]) && isNumber(p[1]);
const isNumbers = (a, n) => Array.isArray(a) && a.length === n && a.every(isNumber);
const isObject = (v) => typeof v === 'object' && v !== null && !Array.isArray(v);

function readConfig(c, arms) {
  if (!isObject(c) || !isNumbers(c.object, 3) || !Array.isArray(c.arms) || c.arms.length !== 2) return null;
  if (!arms.every((arm, i) => isNumbers(c.arms[i], arm.links.length))) return null;
  return { object: c.object, arms: c.arms };
}

/**
 * The numbers a drawing needs, with the format's defaults filled in, or null when the document
 * lacks them (it is then shown by its messages alone). Obstacles whose polygon is not a list of
 * points are left out of the drawing; the core names them in its messages.
 */
export function drawable(doc) {
  if (!isObject(doc) || !isObject(doc.workspace)) return null;
  const { min, max } = doc.workspace;
  if (!isPoint(min) || !isPoint(max) || !(max[0] > min[0]) || !(max[1] > min[1])) return null;
  if (!Array.isArray(doc.arms) || doc.arms.length !== 2) return null;
  const arms = [];
  for (const [i, arm] of doc.arms.entries()) {
    if (!isObject(arm) || !isPoint(arm.base) || !Array.isArray(arm.links) || arm.links.length < 2) return null;
    if (!arm.links.every(isNumber)) return null;
    const n = arm.links.length;
    const limits = Array.isArray(arm.joint_limits) && arm.joint_limits.length === n
      ? arm.joint_limits.map((l) => (isNumbers(l, 2) ? l : null))
      : Array(n).fill(null);
    const velocity = isNumbers(arm.max_velocity, n) ? arm.max_velocity : Array(n).fill(1.0);
    arms.push({
      name: typeof arm.name === 'string' ? arm.name : `arm${i + 1}`,
      base: arm.base,
      links: arm.links,
      radius: isNumber(arm.radius) ? arm.radius : 0,
      limits,
      velocity,
    });
  }
  const object = doc.object;
  if (!isObject(object) || !isNumber(object.length)) return null;
  const half = object.length / 2;
  const grasp = Array.isArray(object.grasp_points) && object.grasp_points.length === 2 &&
    object.grasp_points.every(isPoint) ? object.grasp_points : [[-half, 0], [half, 0]];
  const start = readConfig(doc.start, arms);
  const goal = readConfig(doc.goal, arms);
  if (!start || !goal) return null;
  const obstacles = (Array.isArray(doc.obstacles) ? doc.obstacles : []).map((o, index) => ({
    index,
    name: isObject(o) && typeof o.name === 'string' ? o.name : '',
    polygon: isObject(o) && Array.isArray(o.polygon) && o.polygon.length > 0 && o.polygon.every(isPoint)
      ? o.polygon : null,
  }));
  return {
    name: typeof doc.name === 'string' ? doc.name : 'scene',
    workspace: { min, max },
    armsLayer: doc.arms_layer === 'above' ? 'above' : 'same',
    obstacles,
    arms,
    object: { length: object.length, radius: isNumber(object.radius) ? object.radius : 0, grasp },
    start,
    goal,
  };
}

/** How the core names arm i in its messages ("arm 'left'", or "arm 2" when unnamed). */
export function armLabel(scene, i) {
  const name = scene.arms[i].name;
  return name ? `arm '${name}'` : `arm ${i + 1}`;
}

/** Every body as the core's messages name it, mapped to the bodies it may mean. */
function bodyNames(scene) {
  const names = new Map();
  const add = (text, body) => {
    if (!names.has(text)) names.set(text, []);
    names.get(text).push(body);
  };
  scene.arms.forEach((arm, i) => {
    arm.links.forEach((_, k) => add(`${armLabel(scene, i)} link ${k + 1}`, { kind: 'link', arm: i, link: k }));
  });
  scene.obstacles.forEach((o, i) => {
    add(o.name ? `obstacle '${o.name}'` : `obstacle ${i + 1}`, { kind: 'obstacle', index: i });
  });
  add('bar', { kind: 'bar' });
  add('wall', { kind: 'wall' });
  return names;
}

const collisionPattern = /^(?:scene\.)?(start|goal): (.+) collide$/;

/** True for the core's message that two bodies of the start or goal collide. */
export function isCollisionMessage(message) {
  return collisionPattern.test(message);
}

/**
 * The bodies named by the core's collision messages, as {config: 'start'|'goal', kind, ...}; a
 * name the scene gives two obstacles marks both.
 */
export function collidingBodies(scene, messages) {
  const names = bodyNames(scene);
  const bodies = [];
  for (const message of messages) {
    const match = collisionPattern.exec(message);
    if (!match) continue;
    const [, config, pair] = match;
    // Names may contain " and ": try every split whose two sides are both bodies of the scene.
    for (let at = pair.indexOf(' and '); at >= 0; at = pair.indexOf(' and ', at + 1)) {
      const a = names.get(pair.slice(0, at));
      const b = names.get(pair.slice(at + 5));
      if (a && b) {
        for (const body of [...a, ...b]) bodies.push({ config, ...body });
        break;
      }
    }
  }
  return bodies;
}

/**
 * The errors of `after` that `before` did not have, collisions left out: what makes an edit typed
 * into the panel a refused value rather than a scene to fix by dragging.
 */
export function newErrors(before, after) {
  const known = new Set(before);
  return after.filter((m) => !known.has(m) && !isCollisionMessage(m));
}

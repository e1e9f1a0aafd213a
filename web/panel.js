// The side panel's scene fields: the scene, the bar, the selected obstacle and each arm (base,
// link lengths, radius, joint limits, joint sliders for start and goal, the elbow flip). A value
// typed in is offered to the core; one it refuses is shown beside its field with the core's
// message, and the scene keeps its last value.

const isObject = (v) => typeof v === 'object' && v !== null && !Array.isArray(v);
const fullTurn = 2 * Math.PI;

/** A typed number as a number; other text goes to the core as it is, which names the problem. */
export function typedNumber(text) {
  const t = text.trim();
  if (/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t)) {
    const n = Number(t);
    if (Number.isFinite(n)) return n;
  }
  return t;
}

/** "lo hi" (or "lo, hi") as [lo, hi]; empty text as null (no stop); anything else as typed. */
export function typedLimit(text) {
  const t = text.trim();
  if (t === '') return null;
  const parts = t.split(/[\s,]+/);
  return parts.length === 2 ? parts.map(typedNumber) : t;
}

const shown = (v) => (v === undefined || v === null ? '' : String(v));

function element(tag, attrs = {}, text) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'className') node.className = v;
    else node.setAttribute(k, v);
  }
  if (text !== undefined) node.textContent = text;
  return node;
}

function ensureArray(owner, key, length, fill) {
  if (!Array.isArray(owner[key]) || owner[key].length !== length) owner[key] = Array(length).fill(fill);
  return owner[key];
}

export class ScenePanel {
  /**
   * host: doc(), scene() (drawable or null), selected(), tryEdit(mutate) -> [] when taken, else
   * the core's messages; begin() / live() / end(token) for a slider's drag; flipElbow(config, arm).
   */
  constructor(root, host) {
    this.root = root;
    this.host = host;
    this.fields = [];
    this.sliders = [];
    this.signature = null;
    this.nextId = 1;
  }

  /** Rebuilds the fields when the scene's shape changed, else refreshes their values. */
  render(force = false) {
    const scene = this.host.scene();
    const signature = scene
      ? JSON.stringify([scene.arms.map((a) => a.limits), scene.obstacles.length, this.host.selected()])
      : '';
    if (force || signature !== this.signature) {
      this.signature = signature;
      this.build(scene);
    }
    this.refresh();
  }

  refresh() {
    const doc = this.host.doc();
    if (!doc) return;
    for (const f of this.fields) {
      if (document.activeElement === f.input || f.input.classList.contains('invalid')) continue;
      f.input.value = f.get(doc);
    }
    for (const s of this.sliders) {
      const q = s.get(doc);
      if (document.activeElement !== s.input) s.input.value = String(q);
      s.readout.textContent = Number.isFinite(q) ? `${q.toFixed(3)} rad` : '';
    }
  }

  id(prefix) {
    return `${prefix}-${this.nextId++}`;
  }

  // One labelled field; `get` reads the document, `apply` writes the typed text into a copy.
  field(parent, label, get, apply, { type = 'text', options = null, className = '' } = {}) {
    const id = this.id('field');
    const wrap = element('div', { className: `field ${className}`.trim() });
    wrap.append(element('label', { for: id }, label));
    let input;
    if (options) {
      input = element('select', { id });
      for (const [value, text] of options) {
        const option = element('option', {}, text);
        option.value = value;
        input.append(option);
      }
    } else {
      input = element('input', { id, type, spellcheck: 'false', autocomplete: 'off' });
    }
    const message = element('span', { className: 'field-error', 'aria-live': 'polite' });
    wrap.append(input, message);
    parent.append(wrap);
    const f = { input, message, get };
    input.addEventListener('change', () => {
      const refused = this.host.tryEdit((doc) => apply(doc, input.value));
      if (refused.length) {
        input.classList.add('invalid');
        input.setAttribute('aria-invalid', 'true');
        message.textContent = refused.join('\n');
      } else {
        input.classList.remove('invalid');
        input.removeAttribute('aria-invalid');
        message.textContent = '';
        this.refresh();
      }
    });
    this.fields.push(f);
    return f;
  }

  slider(parent, label, limit, get, set) {
    const id = this.id('joint');
    const wrap = element('div', { className: 'slider' });
    wrap.append(element('label', { for: id }, label));
    const [lo, hi] = limit ?? [-fullTurn, fullTurn];
    const input = element('input', { id, type: 'range', min: String(lo), max: String(hi), step: 'any' });
    const readout = element('output', { for: id });
    wrap.append(input, readout);
    parent.append(wrap);
    let token = null;
    input.addEventListener('input', () => {
      if (token === null) token = this.host.begin();
      set(this.host.doc(), Number(input.value));
      this.host.live();
    });
    input.addEventListener('change', () => {
      if (token !== null) this.host.end(token);
      token = null;
    });
    this.sliders.push({ input, readout, get });
  }

  build(scene) {
    this.fields = [];
    this.sliders = [];
    const doc = this.host.doc();
    if (!scene || !doc) {
      this.root.replaceChildren(element('p', { className: 'muted' }, 'No scene to edit: open one or start a new one.'));
      return;
    }
    const parts = [];

    const general = element('fieldset');
    general.append(element('legend', {}, 'Scene'));
    this.field(general, 'name', (d) => shown(d.name), (d, v) => { d.name = v; });
    this.field(general, 'arms layer', (d) => shown(d.arms_layer ?? 'same'), (d, v) => { d.arms_layer = v; },
      { options: [['same', 'same plane as the bar'], ['above', 'above the bar (Planner 1)']] });
    this.field(general, 'bar length (m)', (d) => shown(d.object?.length), (d, v) => { d.object.length = typedNumber(v); });
    this.field(general, 'bar radius (m)', (d) => shown(d.object?.radius ?? 0), (d, v) => { d.object.radius = typedNumber(v); });
    for (const config of ['start', 'goal']) {
      const row = element('div', { className: 'row' });
      ['x', 'y', 'θ'].forEach((axis, k) => {
        this.field(row, `${config} ${axis}${k < 2 ? ' (m)' : ' (rad)'}`, (d) => shown(d[config]?.object?.[k]),
          (d, v) => { d[config].object[k] = typedNumber(v); }, { className: 'short' });
      });
      general.append(row);
    }
    parts.push(general);

    const selected = this.host.selected();
    if (selected >= 0 && isObject(doc.obstacles?.[selected])) {
      const box = element('fieldset');
      box.append(element('legend', {}, `Obstacle ${selected + 1}`));
      this.field(box, 'name (empty: unnamed)', (d) => shown(d.obstacles[selected]?.name), (d, v) => {
        if (v === '') delete d.obstacles[selected].name;
        else d.obstacles[selected].name = v;
      });
      const n = Array.isArray(doc.obstacles[selected].polygon) ? doc.obstacles[selected].polygon.length : 0;
      box.append(element('p', { className: 'muted' }, `${n} vertices; drag a vertex or the body on the canvas`));
      parts.push(box);
    }

    scene.arms.forEach((arm, i) => {
      const box = element('fieldset', { className: `arm arm${i + 1}` });
      box.append(element('legend', {}, `Arm ${i + 1}`));
      this.field(box, 'name', (d) => shown(d.arms[i].name), (d, v) => { d.arms[i].name = v; });
      const row = element('div', { className: 'row' });
      ['x', 'y'].forEach((axis, k) => {
        this.field(row, `base ${axis} (m)`, (d) => shown(d.arms[i].base?.[k]),
          (d, v) => { d.arms[i].base[k] = typedNumber(v); }, { className: 'short' });
      });
      this.field(row, 'radius (m)', (d) => shown(d.arms[i].radius ?? 0),
        (d, v) => { d.arms[i].radius = typedNumber(v); }, { className: 'short' });
      box.append(row);
      const n = arm.links.length;
      for (let k = 0; k < n; ++k) {
        const linkRow = element('div', { className: 'row' });
        this.field(linkRow, `link ${k + 1} (m)`, (d) => shown(d.arms[i].links[k]),
          (d, v) => { d.arms[i].links[k] = typedNumber(v); }, { className: 'short' });
        // "min max" in radians; empty: the joint turns without stop.
        this.field(linkRow, `joint ${k + 1} stops (rad): min max`, (d) => {
          const l = d.arms[i].joint_limits?.[k];
          return Array.isArray(l) ? l.map(shown).join(' ') : '';
        }, (d, v) => {
          const limits = ensureArray(d.arms[i], 'joint_limits', n, null);
          limits[k] = typedLimit(v);
        }, { className: 'limits' });
        box.append(linkRow);
      }
      for (const config of ['start', 'goal']) {
        const joints = element('div', { className: 'joints' });
        joints.append(element('span', { className: 'caption' }, `${config} joints`));
        for (let k = 0; k < n; ++k) {
          this.slider(joints, `q${k + 1}`, arm.limits[k], (d) => d[config]?.arms?.[i]?.[k],
            (d, v) => { d[config].arms[i][k] = v; });
        }
        const flip = element('button', { type: 'button', className: 'flip' }, `Flip elbow (${config})`);
        flip.title = `The other elbow posture of arm ${i + 1} at the ${config}, the effector where it is`;
        flip.addEventListener('click', () => this.host.flipElbow(config, i));
        joints.append(flip);
        box.append(joints);
      }
      parts.push(box);
    });
    this.root.replaceChildren(...parts);
  }
}

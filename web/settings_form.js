// The plan settings form, built from the core's table of options (planOptionSchema): each
// element with data-option="KEY" becomes that option's field (its label, its input or list with
// the row's choices, its hint, its message), and the core reads every value typed
// (readPlanOptions). The page's markup says which
// options it shows and where: a field inside an element with data-planner="N" is Planner N's,
// the others every planner's. Nothing here knows an option by name.

import { roundTo } from './geometry.js';
import { typedNumber } from './panel.js';

/** The grid as typed: "NXxNYxNTHETA" (the CLI's --grid); the core judges the numbers. */
export function parseGrid(text) {
  const m = /^\s*(\d+)\s*[xX×]\s*(\d+)\s*[xX×]\s*(\d+)\s*$/.exec(text);
  if (!m) throw new Error(`grid: must be NXxNYxNTHETA, such as 128x128x120 (got '${text}')`);
  return [Number(m[1]), Number(m[2]), Number(m[3])];
}

/** A seed as typed: an integer the page can hold exactly (up to 2^53 - 1). */
export function parseSeed(text) {
  const t = text.trim();
  if (/^\d+$/.test(t) && !Number.isSafeInteger(Number(t))) {
    throw new Error(`seed: the page takes seeds up to 2^53 - 1 = ${Number.MAX_SAFE_INTEGER} (got ${t})`);
  }
  return typedNumber(t);
}

/** "3° a cell": the step that a count of cells per turn gives. */
export function stepDegrees(cells) {
  return Number.isInteger(cells) && cells > 0 ? `${roundTo(360 / cells, 3)}° a cell` : '';
}

/** How a field of a schema row reads its text and writes a value. */
export function fieldKind(row) {
  switch (row.type) {
    case 'planner': return { list: true, parse: Number, show: String };
    case 'choice': return { list: true, parse: String, show: String };
    case 'grid': return { list: false, parse: parseGrid, show: (v) => v.join('x') };
    case 'seed': return { list: false, parse: parseSeed, show: String };
    case 'boolean': return { list: true, parse: (t) => t === 'true', show: String };
    default: return { list: false, parse: typedNumber, show: String };
  }
}

function element(tag, text, className) {
  const node = document.createElement(tag);
  if (text !== undefined) node.textContent = text;
  if (className) node.className = className;
  return node;
}

export class SettingsForm {
  /**
   * `root` holds the placeholders; `api` is the wasm module; `choiceLabel(row, value)` names a
   * choice in its list (the planner list's words), `changed(row)` follows a value typed and accepted.
   */
  constructor(root, api, { choiceLabel = (row, v) => String(v), changed = () => {} } = {}) {
    this.api = api;
    this.changed = changed;
    const rows = new Map(JSON.parse(api.planOptionSchema()).map((row) => [row.name, row]));
    this.fields = [];
    for (const holder of root.querySelectorAll('[data-option]')) {
      const row = rows.get(holder.dataset.option);
      if (!row) continue;  // an option this module does not have
      this.fields.push(this.#build(holder, row, choiceLabel));
    }
    this.plannerKey = this.fields.find((f) => f.row.type === 'planner')?.key;
    this.values = this.#fieldsFrom(this.read(''));
    this.extra = {};  // other plan options a link carried, kept and passed on
  }

  // The field of `row` in `holder`: its input (or list) and hint as the markup has them, given
  // the row's label, doc, choices and a place for the core's message.
  #build(holder, row, choiceLabel) {
    const kind = fieldKind(row);
    const input = holder.querySelector('input, select') ?? element(kind.list ? 'select' : 'input');
    if (!input.id) input.id = `${row.name.replaceAll('_', '-')}-${kind.list ? 'select' : 'input'}`;
    input.title = row.doc;
    if (kind.list) {
      const choices = row.type === 'boolean' ? [true, false] : row.choices;
      input.replaceChildren(...choices.map((v) => {
        const option = element('option', choiceLabel(row, v));
        option.value = String(v);
        return option;
      }));
    } else {
      Object.assign(input, { type: 'text', spellcheck: false, autocomplete: 'off' });
    }
    const label = element('label', row.label);
    label.htmlFor = input.id;
    const hint = holder.querySelector('.field-hint');
    if (hint) input.setAttribute('aria-describedby', hint.id);
    const message = element('span', '', 'field-error');
    message.setAttribute('aria-live', 'polite');
    holder.replaceChildren(...[label, input, hint, message].filter(Boolean));
    const planner = holder.closest('[data-planner]')?.dataset.planner ?? null;
    const field = { key: row.name, row, input, hint, planner, ...kind };
    input.addEventListener('change', () => this.#typed(field));
    return field;
  }

  /** The core's reading of an options document, every key normalized; throws its message. */
  read(text) {
    return JSON.parse(this.api.readPlanOptions(text));
  }

  #fieldsFrom(normalized) {
    return Object.fromEntries(this.fields.map(({ key }) => [key, structuredClone(normalized[key])]));
  }

  get planner() {
    return this.values[this.plannerKey];
  }

  /** The settings that apply to the values' planner: what is sent and linked. */
  settings(values = this.values) {
    const planner = String(values[this.plannerKey]);
    const shown = this.fields.filter((f) => f.planner === null || f.planner === planner);
    return Object.fromEntries(shown.map(({ key }) => [key, structuredClone(values[key])]));
  }

  /** The plan options the fields give: the link's other options, then the settings shown. */
  options(values = this.values) {
    return { ...this.extra, ...this.settings(values) };
  }

  linkSettingsText() {
    return JSON.stringify({ ...this.settings(), ...this.extra });
  }

  /** Sets one value if the core accepts the options it gives; returns the core's refusal or null. */
  trySet(key, value) {
    const candidate = { ...this.values, [key]: value };
    try {
      this.read(JSON.stringify(this.options(candidate)));
    } catch (error) {
      return error;
    }
    this.values = candidate;
    const field = this.fields.find((f) => f.key === key);
    if (field) {
      field.input.value = field.show(value);
      this.#message(field, '');
      this.#hint(field);
    }
    this.showPlanner();
    return null;
  }

  // A field changed: a refused value keeps the last valid one (a list goes back to it).
  #typed(field) {
    let value;
    let refusal;
    try {
      value = field.parse(field.input.value);
      refusal = this.trySet(field.key, value);
    } catch (error) {
      refusal = error;
    }
    if (refusal) {
      this.#message(field, `${refusal.message}; keeping the last valid value`);
      if (field.list) field.input.value = field.show(this.values[field.key]);
      return;
    }
    this.changed(field.row);
  }

  #message(field, text) {
    const { input } = field;
    input.classList.toggle('invalid', text !== '');
    if (text) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
    input.parentElement.querySelector('.field-error').textContent = text;
  }

  #hint(field) {
    if (field.hint && field.row.unit === 'cells per turn') {
      field.hint.textContent = stepDegrees(this.values[field.key]);
    }
  }

  /** Shows the selected planner's own settings and hides the other planners'. */
  showPlanner() {
    const planner = String(this.planner);
    for (const node of document.querySelectorAll('[data-planner]')) {
      node.hidden = node.dataset.planner !== planner;
    }
  }

  /** Writes every value into its field, clears the messages; `extraNote` shows a link's others. */
  show(extraNote) {
    for (const field of this.fields) {
      field.input.value = field.show(this.values[field.key]);
      this.#message(field, '');
      this.#hint(field);
    }
    this.showPlanner();
    const extra = Object.keys(this.extra);
    extraNote.hidden = extra.length === 0;
    extraNote.textContent = extra.length ? `Also from the link: ${JSON.stringify(this.extra)}` : '';
  }

  /**
   * The settings of a link: the core reads them, the form keeps those it has fields for (of
   * every planner: another planner's wait in its hidden fields) and passes the rest on.
   */
  fromLink(settingsText) {
    const normalized = this.read(settingsText);
    let given = {};
    try {
      given = JSON.parse(settingsText) ?? {};
    } catch {
      // the core has read it: an empty text
    }
    const values = this.#fieldsFrom({ ...normalized, ...given });
    for (const { key, row } of this.fields) {
      if (row.type === 'seed' && !Number.isSafeInteger(values[key])) {
        throw new Error(`${key}: the page takes seeds up to 2^53 - 1 = ${Number.MAX_SAFE_INTEGER}; this link's is larger`);
      }
    }
    const keys = new Set(this.fields.map((f) => f.key));
    this.extra = Object.fromEntries(Object.entries(given).filter(([k]) => !keys.has(k)));
    this.values = values;
  }
}

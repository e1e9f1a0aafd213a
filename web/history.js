// Undo and redo over whole states (the page keeps scene texts): a state is recorded before each
// edit, and undo hands back the one before the current.

const sizeOf = (state) => (typeof state === 'string' ? state.length : 0);

export class History {
  /**
   * `limit`: how many undo steps are kept; `maxChars`: how many characters of text states in all
   * (a big scene edited many times would otherwise hold its text hundreds of times). Past either,
   * the oldest steps go first; the last one is always kept.
   */
  constructor(limit = 500, maxChars = 64 * 1024 * 1024) {
    if (!Number.isInteger(limit) || limit < 1) throw new RangeError(`history limit must be a positive integer (got ${limit})`);
    if (!(maxChars > 0)) throw new RangeError(`history size must be positive (got ${maxChars})`);
    this.limit = limit;
    this.maxChars = maxChars;
    this.past = [];
    this.future = [];
    this.chars = 0;
  }

  get canUndo() {
    return this.past.length > 0;
  }

  get canRedo() {
    return this.future.length > 0;
  }

  /** Records an edit from `before` to `after`; an edit that changes nothing is not recorded. */
  record(before, after) {
    if (before === after) return false;
    this.past.push(before);
    this.chars += sizeOf(before);
    for (const dropped of this.future) this.chars -= sizeOf(dropped);
    this.future = [];
    while (this.past.length > 1 && (this.past.length > this.limit || this.chars > this.maxChars)) {
      this.chars -= sizeOf(this.past.shift());
    }
    return true;
  }

  /** The state before `current`, or null when there is none; `current` becomes redoable. */
  undo(current) {
    if (this.past.length === 0) return null;
    this.future.push(current);
    const state = this.past.pop();
    this.chars += sizeOf(current) - sizeOf(state);
    return state;
  }

  /** The state undone last, or null; `current` becomes undoable again. */
  redo(current) {
    if (this.future.length === 0) return null;
    this.past.push(current);
    const state = this.future.pop();
    this.chars += sizeOf(current) - sizeOf(state);
    return state;
  }

  /** Forgets every state (a new document was opened). */
  clear() {
    this.past = [];
    this.future = [];
    this.chars = 0;
  }
}

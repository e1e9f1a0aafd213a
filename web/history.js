// Undo and redo over whole states (the page keeps scene texts): a state is recorded before each
// edit, and undo hands back the one before the current.

export class History {
  /** `limit`: how many undo steps are kept; the oldest go first. */
  constructor(limit = 500) {
    if (!Number.isInteger(limit) || limit < 1) throw new RangeError(`history limit must be a positive integer (got ${limit})`);
    this.limit = limit;
    this.past = [];
    this.future = [];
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
    if (this.past.length > this.limit) this.past.shift();
    this.future = [];
    return true;
  }

  /** The state before `current`, or null when there is none; `current` becomes redoable. */
  undo(current) {
    if (this.past.length === 0) return null;
    this.future.push(current);
    return this.past.pop();
  }

  /** The state undone last, or null; `current` becomes undoable again. */
  redo(current) {
    if (this.future.length === 0) return null;
    this.past.push(current);
    return this.future.pop();
  }

  /** Forgets every state (a new document was opened). */
  clear() {
    this.past = [];
    this.future = [];
  }
}

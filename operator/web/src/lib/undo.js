// Undo/redo over immutable snapshots. The editor's maps are a few hundred points, so keeping
// whole snapshots is simpler and cheaper to get right than inverse operations; `limit` bounds
// the memory a long editing session can hold.

export class History {
  /** @param {unknown} initial @param {number} limit snapshots kept behind the present */
  constructor(initial, limit = 200) {
    if (!Number.isInteger(limit) || limit < 1) {
      throw new RangeError(`History limit must be an integer >= 1, got ${limit}`);
    }
    this.limit = limit;
    this.past = [];
    this.present = initial;
    this.future = [];
  }

  /** Records a new present; a change after an undo drops the redo branch. */
  push(next) {
    if (next === this.present) return;
    this.past.push(this.present);
    if (this.past.length > this.limit) this.past.shift();
    this.present = next;
    this.future = [];
  }

  canUndo() {
    return this.past.length > 0;
  }

  canRedo() {
    return this.future.length > 0;
  }

  undo() {
    if (!this.canUndo()) return this.present;
    this.future.push(this.present);
    this.present = this.past.pop();
    return this.present;
  }

  redo() {
    if (!this.canRedo()) return this.present;
    this.past.push(this.present);
    this.present = this.future.pop();
    return this.present;
  }

  /** Starts over from `value` (a map opened or reloaded): nothing to undo into. */
  reset(value) {
    this.past = [];
    this.future = [];
    this.present = value;
  }
}

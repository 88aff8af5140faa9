// The hash table computeCreasedNormals welds positions, uvs and colours with (a Map of string keys takes seconds on a
// million vertices).

/** Open-addressed hash table from three int32 keys to dense ids 0, 1, 2, … in order of first appearance. */
export class TripleTable {
  private readonly slots: Int32Array; // id + 1, 0 = empty
  private readonly keys: Int32Array;
  private readonly mask: number;
  size = 0;

  constructor(capacity: number) {
    let tableSize = 16;
    while (tableSize < capacity * 2) tableSize *= 2;
    this.slots = new Int32Array(tableSize);
    this.mask = tableSize - 1;
    this.keys = new Int32Array(Math.max(1, capacity) * 3);
  }

  idOf(a: number, b: number, c: number): number {
    // Multiply-xor mixing: the plain xor of three products clusters badly on grid-like data under linear probing.
    let h = Math.imul(a, 0x9e3779b1) ^ Math.imul(b ^ (b >>> 16), 0x85ebca77) ^ Math.imul(c ^ (c >>> 13), 0xc2b2ae3d);
    h ^= h >>> 15;
    h = Math.imul(h, 0x2c1b3c6d);
    h ^= h >>> 12;
    let slot = h & this.mask;
    for (;;) {
      const entry = this.slots[slot] as number;
      if (entry === 0) {
        const id = this.size++;
        this.keys[3 * id] = a;
        this.keys[3 * id + 1] = b;
        this.keys[3 * id + 2] = c;
        this.slots[slot] = id + 1;
        return id;
      }
      const k = 3 * (entry - 1);
      if (this.keys[k] === a && this.keys[k + 1] === b && this.keys[k + 2] === c) return entry - 1;
      slot = (slot + 1) & this.mask;
    }
  }
}

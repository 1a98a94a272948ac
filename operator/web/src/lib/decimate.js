// Series decimation for plots. A run is 100 Hz for minutes (tens of thousands of cycles); a
// chart a thousand pixels wide needs no more than two points a pixel. Min/max per bucket keeps
// every spike visible, which plain every-Nth sampling would drop (a cross-track peak is the
// thing the operator looks for).

/**
 * @param {number[]} t strictly the x values, same length as every series
 * @param {Record<string, number[]>} series
 * @param {number} buckets at most 2 * buckets points come out (each bucket's min and max)
 * @returns {{t: number[], series: Record<string, number[]>}}
 */
export function decimateMinMax(t, series, buckets, key) {
  if (!Number.isInteger(buckets) || buckets < 1) {
    throw new RangeError(`decimate: buckets must be an integer >= 1, got ${buckets}`);
  }
  for (const [name, ys] of Object.entries(series)) {
    if (ys.length !== t.length) {
      throw new RangeError(`decimate: series '${name}' has ${ys.length} values, t has ${t.length}`);
    }
  }
  const n = t.length;
  if (n <= 2 * buckets) return { t: t.slice(), series: copySeries(series) };
  const names = Object.keys(series);
  // The bucket's extremes are chosen on one series (`key`, default the first) so every series
  // keeps the same sample instants: the charts' cursors then line up.
  const pick = series[key ?? names[0]];
  const outT = [];
  const out = Object.fromEntries(names.map((k) => [k, []]));
  for (let b = 0; b < buckets; ++b) {
    const lo = Math.floor((b * n) / buckets);
    const hi = Math.floor(((b + 1) * n) / buckets);
    let iMin = lo;
    let iMax = lo;
    for (let i = lo + 1; i < hi; ++i) {
      if (pick[i] < pick[iMin]) iMin = i;
      if (pick[i] > pick[iMax]) iMax = i;
    }
    const order = iMin === iMax ? [iMin] : iMin < iMax ? [iMin, iMax] : [iMax, iMin];
    for (const i of order) {
      outT.push(t[i]);
      for (const k of names) out[k].push(series[k][i]);
    }
  }
  return { t: outT, series: out };
}

function copySeries(series) {
  return Object.fromEntries(Object.entries(series).map(([k, v]) => [k, v.slice()]));
}

/**
 * A fixed-length window of live samples for the strip charts: appends drop the oldest, so
 * a console left open all day holds the same memory as after a minute.
 */
export class StripBuffer {
  /** @param {string[]} names @param {number} capacity samples kept */
  constructor(names, capacity) {
    if (!Number.isInteger(capacity) || capacity < 2) {
      throw new RangeError(`StripBuffer capacity must be an integer >= 2, got ${capacity}`);
    }
    this.capacity = capacity;
    this.names = names;
    this.t = [];
    this.data = Object.fromEntries(names.map((k) => [k, []]));
  }

  /** @param {number} t_s @param {Record<string, number|null>} values missing names get null */
  push(t_s, values) {
    this.t.push(t_s);
    for (const k of this.names) {
      const v = values[k];
      this.data[k].push(typeof v === 'number' && Number.isFinite(v) ? v : null);
    }
    if (this.t.length > this.capacity) {
      this.t.shift();
      for (const k of this.names) this.data[k].shift();
    }
  }

  /** uPlot's column layout: [x, ...series] in `names` order. */
  columns(names = this.names) {
    return [this.t, ...names.map((k) => this.data[k])];
  }
}

/** Histogram of `values` into `bins` equal bins over [lo, hi]; outside values are clamped. */
export function histogram(values, bins, lo, hi) {
  if (!(hi > lo)) throw new RangeError(`histogram: need hi > lo, got [${lo}, ${hi}]`);
  const counts = new Array(bins).fill(0);
  const width = (hi - lo) / bins;
  for (const v of values) {
    if (!Number.isFinite(v)) continue;
    const i = Math.min(bins - 1, Math.max(0, Math.floor((v - lo) / width)));
    counts[i] += 1;
  }
  const edges = counts.map((_, i) => lo + i * width);
  return { edges, counts };
}

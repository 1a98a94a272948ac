// uPlot wrappers: strip charts of live values and plots of a recorded run.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

const palette = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd'];

/**
 * @param {HTMLElement} el
 * @param {string} title
 * @param {string[]} labels the series after x
 * @param {{xLabel?: string, time?: boolean, height?: number, bars?: boolean}} opts
 */
export function makeChart(el, title, labels, opts = {}) {
  const width = Math.max(280, el.clientWidth || 420);
  const u = new uPlot(
    {
      title,
      width,
      height: opts.height ?? 160,
      scales: { x: { time: opts.time ?? false } },
      axes: [{ label: opts.xLabel ?? 't (s)' }, {}],
      series: [
        {},
        ...labels.map((label, i) => ({
          label,
          stroke: palette[i % palette.length],
          width: 1.5,
          spanGaps: false,
          ...(opts.bars ? { paths: uPlot.paths.bars({ size: [0.9] }), fill: palette[i] + '88' } : {}),
        })),
      ],
    },
    [[], ...labels.map(() => [])],
    el,
  );
  return u;
}

/** A row of strip charts fed from one StripBuffer, redrawn at most once per animation frame. */
export function stripCharts(container, buffer, specs) {
  const charts = specs.map((spec) => {
    const el = document.createElement('div');
    el.className = 'chart';
    container.appendChild(el);
    return { spec, u: makeChart(el, spec.title, spec.names.map((n) => spec.labels?.[n] ?? n)) };
  });
  let pending = false;
  let destroyed = false;
  return {
    update() {
      if (pending || destroyed) return;
      pending = true;
      requestAnimationFrame(() => {
        pending = false;
        // A frame queued before the page was left must not draw into destroyed charts.
        if (destroyed) return;
        for (const c of charts) c.u.setData(buffer.columns(c.spec.names));
      });
    },
    destroy() {
      destroyed = true;
      for (const c of charts) c.u.destroy();
    },
  };
}

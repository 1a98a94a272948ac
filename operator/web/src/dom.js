// A few DOM helpers: the pages build small trees by hand, no framework.

/** h('button', {onclick, class: 'x'}, 'text', child) */
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith('on')) el.addEventListener(k.slice(2), v);
    else if (k === 'class') el.className = v;
    else if (v === true) el.setAttribute(k, '');
    else el.setAttribute(k, String(v));
  }
  for (const c of children.flat()) {
    if (c === null || c === undefined || c === false) continue;
    el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return el;
}

/** A definition list of label -> value cells, updated in place by key. */
export function fields(container, labels) {
  const cells = {};
  const dl = h('dl', { class: 'fields' });
  for (const [key, label] of Object.entries(labels)) {
    cells[key] = h('dd', { 'data-field': key }, '–');
    dl.append(h('dt', {}, label), cells[key]);
  }
  container.append(dl);
  return (values) => {
    for (const [k, v] of Object.entries(values)) if (cells[k]) cells[k].textContent = v;
  };
}

export const fmt = (v, digits = 2, unit = '') =>
  typeof v === 'number' && Number.isFinite(v) ? `${v.toFixed(digits)}${unit ? ' ' + unit : ''}` : '–';

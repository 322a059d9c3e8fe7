// SPDX-License-Identifier: BSD-3-Clause
// Shared by the report and the replay page: the data block the C++ writer inlines into the page
// (include/sinew/report/*.hpp) and its base64-encoded little-endian float arrays.

/** The JSON object of <script type="application/json" id="sinew-data">. */
export function readData() {
  const el = document.getElementById('sinew-data');
  if (!el) throw new Error('sinew: the page has no data block (#sinew-data)');
  return JSON.parse(el.textContent);
}

function bytes(b64) {
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out.buffer;
}

/** A base64 string of little-endian float32 values as a Float32Array. */
export const f32 = (b64) => new Float32Array(bytes(b64));
/** A base64 string of little-endian float64 values as a Float64Array. */
export const f64 = (b64) => new Float64Array(bytes(b64));

/** Ten distinguishable line colours (Tableau 10). */
export const palette = ['#4e79a7', '#f28e2b', '#e15759', '#76b7b2', '#59a14f',
  '#edc948', '#b07aa1', '#ff9da7', '#9c755f', '#bab0ac'];

/** Adds a <style> element with the given CSS text to the page. */
export function addStyle(css) {
  const s = document.createElement('style');
  s.textContent = css;
  document.head.appendChild(s);
}

/** Creates an element with a class and optional text, appended to parent. */
export function el(parent, tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  parent.appendChild(e);
  return e;
}

export const pageCss = `
body { font: 14px/1.4 system-ui, sans-serif; margin: 0; color: #222; background: #fff; }
h1 { font-size: 20px; margin: 12px 16px; }
.sinew-error { color: #b00; margin: 16px; white-space: pre-wrap; }
`;

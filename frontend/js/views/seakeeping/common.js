// What the seakeeping view's parts share: limits, the hull's geometry, list parsing, warnings,
// the result toolbar and the conventions block.

import { api } from "../../core/api.js";
import { h, fmt, particulars, inputValue, isNum, designDraft, inp, r3, warningItemsCard } from "../../core/ui.js";
import { sectionsOf } from "../../core/hull.js";
import { mpsToFn } from "../../core/units.js";

export const MAX_SPEEDS = 20; // the rao kind's limit

export const MAX_OMEGAS = 400;

export const MAX_POINTS = 50;

export const MAX_GRID = 2500;

export const HEADINGS = [
  [180, "180° head"],
  [135, "135° bow quartering"],
  [90, "90° beam"],
  [45, "45° stern quartering"],
  [0, "0° following"],
];

export const SEA_PRESETS = [
  { id: "seed002", name: "Seed 002 Table 2: JONSWAP 0.1 m, 9.967 s", sea: { spectrum: "jonswap", Hs_m: 0.1, Tp_s: 9.967, gamma: 3.3 },
    note: "Maxsurf’s lake sea of seed 002 (a swell: Tp/√Hs = 31.5, outside DNV’s JONSWAP range)." },
];

export const SPECTRA = [["jonswap", "JONSWAP"], ["pm", "Pierson–Moskowitz"], ["ittc", "ITTC (two-parameter)"], ["bretschneider", "Bretschneider"]];

export const SPEED_UNITS = {
  fr: { label: "Froude number Fn", short: "Fn" },
  mps: { label: "m/s", short: "m/s" },
  kn: { label: "knots", short: "kn" },
};

// ---------- geometry ----------

export function geometry(hull) {
  const p = particulars(hull);
  const secs = sectionsOf(hull);
  const xs = secs.map((s) => s.x);
  const xMin = xs.length ? Math.min(...xs) : 0;
  const xMax = xs.length ? Math.max(...xs) : (isNum(p.L) ? p.L : 1);
  const hs = hull.hydrostatics && typeof hull.hydrostatics === "object" ? hull.hydrostatics : {};
  const L = isNum(hs.lwl_m) && hs.lwl_m > 0 ? hs.lwl_m : isNum(p.L) ? p.L : xMax - xMin;
  const B = isNum(p.B) ? p.B : (secs.length ? 2 * Math.max(...secs.flatMap((s) => s.y)) : null);
  const D = isNum(p.D) ? p.D : (secs.length ? Math.max(...secs.flatMap((s) => s.z)) : null);
  return { p, secs, xMin, xMax, L, B, D, T: designDraft(hull), lcb: isNum(hs.lcb_m) ? hs.lcb_m : null };
}

/** Half-breadth of each section at height z (linear between offsets; null above the section). */
export function halfBreadthsAt(secs, z) {
  return secs.map((s) => {
    const n = s.z.length;
    for (let i = 0; i + 1 < n; i++) {
      const z0 = s.z[i];
      const z1 = s.z[i + 1];
      if ((z0 - z) * (z1 - z) <= 0 && z1 !== z0) return s.y[i] + ((s.y[i + 1] - s.y[i]) * (z - z0)) / (z1 - z0);
      if (z0 === z) return s.y[i];
    }
    return z <= s.z[0] ? 0 : null;
  });
}

// ---------- form ----------

export { parseList } from "../../core/ui.js";

// ---------- shared result helpers ----------

export const arr = (v) => (Array.isArray(v) ? v : []);

export const num = (v) => (isNum(v) ? v : null);

export function toolbar(summary, tools) {
  return h("section", { class: "card res-toolbar" }, h("div", { class: "res-summary" }, summary), h("div", { class: "tools" }, tools));
}

export function links(jobId, kind) {
  return [
    h("a", { class: "btn small ghost", href: api.jobJsonUrl(jobId), download: `${kind}_${jobId}.json`, title: "The result as JSON (GET /jobs/{id}/result.json)" }, "⤓ JSON"),
    h("a", { class: "btn small ghost", href: api.jobCsvUrl(jobId), download: `${kind}_${jobId}.csv`, id: `sk-${kind}-csv`, title: "The result table from the API (GET /jobs/{id}/result.csv)" }, "⤓ result.csv"),
  ];
}

/** Warnings: every distinct message once, with where it applies. */
export function warningsCard(id, groups, sub) {
  if (!groups.size) return null;
  const items = [...groups.entries()].map(([text, where]) => h("li", {}, h("span", { class: "wtext" }, text), where.size ? h("span", { class: "muted" }, ` — ${[...where].join("; ")}`) : null));
  return warningItemsCard(id, items, { sub });
}

export function addWarning(groups, text, where) {
  if (!groups.has(text)) groups.set(text, new Set());
  if (where) groups.get(text).add(where);
}

export function conventionsBlock(conv) {
  const entries = Object.entries(conv || {});
  if (!entries.length) return null;
  return h("details", { class: "more conventions" }, h("summary", {}, "Conventions"),
    h("ul", { class: "warnings" }, entries.map(([k, v]) => h("li", {}, h("strong", {}, k.replace(/_/g, " ")), ": ", String(v)))));
}

// ---------- RAO result ----------

export const hdg = (d) => `${inputValue(d)}°`;

export function speedLabel(u, L) {
  const fn = isNum(L) && L > 0 ? mpsToFn(u, L) : null;
  return isNum(fn) ? `Fn ${fmt(fn, { sig: 3 })} (${fmt(u, { sig: 3 })} m/s)` : `${fmt(u, { sig: 3 })} m/s`;
}

export { inp, r3 };

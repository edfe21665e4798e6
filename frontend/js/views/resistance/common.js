// What the resistance view's parts share: limits, colours, regimes, units and the case list.

import { isNum, inp } from "../../core/ui.js";
import { COLORS, plotText } from "../../core/plots.js";

export const MAX_SPEEDS = 200;

/** One colour (and marker symbol) per compared craft. */
export const CASE_COLORS = [COLORS.main, COLORS.aft, COLORS.trough, COLORS.accent, COLORS.crest, "#0f8b8d", "#7a5c1e", COLORS.muted, "#d35400", "#2c3e50", "#16a085", "#8e8e00"];

const CASE_SYMBOLS = ["circle", "square", "diamond", "triangle-down", "pentagon", "hexagon", "star", "cross", "x", "triangle-left", "triangle-right", "hourglass"];

export const REGIMES = {
  displacement: { fill: "rgba(122,135,148,0.16)", text: "displacement speed (Fn∇ < 1)", badge: "na" },
  "pre-planing": { fill: "rgba(233,196,106,0.24)", text: "pre-planing (1 ≤ Fn∇ < 2)", badge: "warn" },
  planing: { fill: null, text: "planing (Fn∇ ≥ 2)", badge: "pass" },
  no_solution: { fill: "rgba(179,38,30,0.12)", text: "no solution", badge: "fail" },
};

export const PORPOISING = {
  stable: { color: COLORS.trough, text: "stable", badge: "pass" },
  porpoising: { color: COLORS.crest, text: "porpoising", badge: "fail" },
  off_chart: { color: "#9aa5b1", text: "off the chart", badge: "na" },
  unknown: { color: "#c5cdd6", text: "unknown", badge: "na" },
};

export const X_AXES = {
  kn: { key: "speed_kn", title: "Speed V [kn]", hover: "V = %{x:.2f} kn", csv: "speed_kn" },
  mps: { key: "speed_mps", title: "Speed V [m/s]", hover: "V = %{x:.3f} m/s", csv: "speed_mps" },
  fr: { key: "froude_length", title: "Length Froude number Fn = V/√(g·L) [–]", hover: "Fn = %{x:.3f}", csv: "froude_length" },
  frv: { key: "froude_volume", title: "Volume Froude number Fn∇ = V/√(g·∇^⅓) [–]", hover: "Fn∇ = %{x:.3f}", csv: "froude_volume" },
};

export const SPEED_UNITS = {
  kn: { param: "speeds_kn", label: "kn", axis: "kn" },
  mps: { param: "speeds_mps", label: "m/s", axis: "mps" },
  fr: { param: "froude_numbers", label: "Fn", axis: "fr" },
};

export const COMPONENTS = [
  ["pressure_drag_N", "Pressure (induced) drag", "#1f4e79"],
  ["friction_N", "Friction", "#3a8dde"],
  ["spray_N", "Whisker spray", "#2e8b57"],
  ["air_N", "Air", "#c7a76b"],
  ["appendage_N", "Appendages", "#b8501f"],
];

// ---------- form ----------

export const uid = () => Math.random().toString(36).slice(2, 7);

// ---------- result ----------

export const arr = (v) => (Array.isArray(v) ? v : []);

export const num = (v) => (isNum(v) ? v : null);

/** The result's crafts: `cases` when several were asked, else the result itself. */
export function casesOf(res) {
  const list = Array.isArray(res.cases) && res.cases.length ? res.cases : [res];
  return list.map((c, i) => ({
    ...c,
    // The API names a lone direct-input craft "case 1": say what it is.
    label: list.length === 1 && c.craft && c.craft.source === "direct" && (!c.label || /^case \d+$/.test(c.label))
      ? "Savitsky inputs (no hull)"
      : c.label || (c.craft && c.craft.hull_name) || `case ${i + 1}`,
    color: CASE_COLORS[i % CASE_COLORS.length],
    symbol: CASE_SYMBOLS[i % CASE_SYMBOLS.length],
    n: arr(c.speed_mps).length,
  }));
}

/** N or kN, W or kW, from the largest value. */
export function forceUnit(cases) {
  const m = Math.max(0, ...cases.flatMap((c) => arr(c.resistance_N).filter(isNum).map(Math.abs)));
  return m >= 1e4 ? { unit: "kN", k: 1e-3 } : { unit: "N", k: 1 };
}

export function powerUnit(cases) {
  const m = Math.max(0, ...cases.flatMap((c) => [...arr(c.delivered_power_W), ...arr(c.effective_power_W)].filter(isNum).map(Math.abs)));
  return m >= 1e6 ? { unit: "MW", k: 1e-6 } : m >= 1e3 ? { unit: "kW", k: 1e-3 } : { unit: "W", k: 1 };
}

export const scaled = (a, k) => arr(a).map((v) => (isNum(v) ? v * k : null));

export function xOf(c, axis) {
  return arr(c[X_AXES[axis].key]).map(num);
}

/** A trace name: the label of the craft only when several are compared. */
export function tname(what, c, cases) {
  return cases.length > 1 ? `${what} — ${plotText(c.label)}` : what;
}

function multi(cases) {
  return cases.length > 1;
}

export { inp };

// plotly.js helpers: a card with a title and a CSV download button per plot, a sober base
// layout, and `data-ready="1"` on the plot container once Plotly.newPlot has resolved.

import { h } from "./ui.js";

export const COLORS = {
  ink: "#1b2733",
  main: "#1f4e79",
  fore: "#1f6fb2",
  aft: "#b8501f",
  calm: "#1f4e79",
  crest: "#c0392b",
  trough: "#2e8b57",
  water: "#3a8dde",
  grid: "#e3e7ec",
  muted: "#7a8794",
  accent: "#8e44ad",
};

function plotly() {
  if (window.Plotly) return Promise.resolve(window.Plotly);
  // plotly.min.js is a deferred classic script; wait for it if a module got here first.
  return new Promise((resolve, reject) => {
    const t0 = Date.now();
    const tick = () => {
      if (window.Plotly) resolve(window.Plotly);
      else if (Date.now() - t0 > 15000) reject(new Error("plotly.js did not load from /static/plotly.min.js"));
      else setTimeout(tick, 50);
    };
    tick();
  });
}

export function axisTitle(text) {
  return { text, standoff: 8 };
}

export function baseLayout(extra = {}) {
  const axis = {
    gridcolor: COLORS.grid,
    zerolinecolor: "#b9c2cc",
    linecolor: "#9aa5b1",
    ticks: "outside",
    tickcolor: "#9aa5b1",
    mirror: true,
    showline: true,
    automargin: true,
  };
  return {
    margin: { l: 60, r: 20, t: 10, b: 50 },
    font: { family: "Inter, 'Segoe UI', Roboto, Helvetica, Arial, sans-serif", size: 12, color: COLORS.ink },
    paper_bgcolor: "#ffffff",
    plot_bgcolor: "#ffffff",
    hovermode: "closest",
    legend: { orientation: "h", x: 0, y: 1.02, yanchor: "bottom", bgcolor: "rgba(255,255,255,0)" },
    ...extra,
    xaxis: { ...axis, ...(extra.xaxis || {}) },
    yaxis: { ...axis, ...(extra.yaxis || {}) },
    ...(extra.yaxis2 ? { yaxis2: { ...axis, mirror: false, ...extra.yaxis2 } } : {}),
  };
}

const CONFIG = {
  responsive: true,
  displaylogo: false,
  modeBarButtonsToRemove: ["lasso2d", "select2d", "autoScale2d"],
};

// ---------- CSV ----------

/** A text cell that a spreadsheet would run as a formula (=, +, -, @, tab, CR first) gets a
 * leading apostrophe; numbers stay numbers. The server's CSVs do the same. */
export function neutralCell(s) {
  return /^[=+\-@\t\r]/.test(s) && !(s.trim() !== "" && Number.isFinite(Number(s))) ? `'${s}` : s;
}

function csvCell(v) {
  if (v === null || v === undefined || (typeof v === "number" && !Number.isFinite(v))) return "";
  const s = typeof v === "number" ? String(v) : neutralCell(String(v));
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

export function toCsv(header, rows) {
  return [header, ...rows].map((r) => r.map(csvCell).join(",")).join("\n") + "\n";
}

export function downloadText(filename, text, mime = "text/csv") {
  const blob = new Blob([text], { type: `${mime};charset=utf-8` });
  const url = URL.createObjectURL(blob);
  const a = h("a", { href: url, download: filename, style: "display:none" });
  document.body.append(a);
  a.click();
  setTimeout(() => {
    URL.revokeObjectURL(url);
    a.remove();
  }, 1000);
}

/** Long-format CSV of the line traces: series, x, y (the axis titles give the column units). */
export function tracesCsv(traces, xName, yName) {
  const rows = [];
  for (const t of traces) {
    if (t.csv === false || !t.x || !t.y) continue;
    const n = Math.min(t.x.length, t.y.length);
    for (let i = 0; i < n; i++) rows.push([t.name || "", t.x[i], t.y[i]]);
  }
  return toCsv(["series", xName, yName], rows);
}

// ---------- cards ----------

/**
 * A card holding one plot: header with title and "CSV" button, then the plot container.
 * `csv` is a function returning {filename, text} at click time.
 */
export function plotCard({ id, title, subtitle, height = 380, extraButtons = [] }) {
  const plotEl = h("div", { id, class: "plot", style: `height:${height}px`, "data-ready": "0" });
  const csvBtn = h("button", { type: "button", class: "btn small ghost csv-btn", "data-plot": id, title: "Download the plotted data as CSV", disabled: true }, "⤓ CSV");
  const card = h("section", { class: "card plot-card" },
    h("div", { class: "card-head" },
      h("div", {}, h("h3", {}, title), subtitle ? h("div", { class: "sub" }, subtitle) : null),
      h("div", { class: "tools" }, extraButtons, csvBtn)),
    plotEl);
  let csvFn = null;
  csvBtn.addEventListener("click", () => {
    if (!csvFn) return;
    const { filename, text } = csvFn();
    downloadText(filename, text);
  });
  return {
    card,
    plotEl,
    csvBtn,
    setCsv(fn) {
      csvFn = fn;
      csvBtn.disabled = !fn;
    },
  };
}

/** Plotly.newPlot, then data-ready="1". Returns the promise. */
export async function renderPlot(el, traces, layout, config = {}) {
  el.dataset.ready = "0";
  const P = await plotly();
  await P.newPlot(el, traces, layout, { ...CONFIG, ...config });
  el.dataset.ready = "1";
  return el;
}

export function purge(el) {
  if (window.Plotly && el) window.Plotly.purge(el);
}

/** User text (a record label, a point name) made safe for Plotly's names, titles and hover
 * templates, which read a subset of HTML and %{...} placeholders. */
export function plotText(s) {
  return String(s).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&#34;").replace(/%/g, "&#37;");
}

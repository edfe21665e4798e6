// The resistance result: summary, warnings, the per-speed table and the craft used.

import { api } from "../../core/api.js";
import { h, fmt, DASH, isNum, warningItemsCard } from "../../core/ui.js";
import { plotCard } from "../../core/plots.js";
import { REGIMES, PORPOISING, X_AXES, SPEED_UNITS, arr, num, casesOf, forceUnit, powerUnit } from "./common.js";
import { drawPower, drawAttitude, drawComponents, drawPorpoising } from "./plots.js";

export function renderResult(res, jobId, job, { useCraft } = {}) {
  const nodes = [];
  const plots = [];
  const cases = casesOf(res);
  cases.forEach((c, i) => (c.index = i));
  const several = cases.length > 1;
  const params = (job && job.params) || {};
  const speedParam = Object.keys(SPEED_UNITS).find((k) => Array.isArray(params[SPEED_UNITS[k].param]));
  const view = { x: speedParam ? SPEED_UNITS[speedParam].axis : "kn" };

  // Toolbar: x-axis choice for the speed plots and the API's CSV/JSON.
  const xSel = h("select", { id: "res-xaxis", "aria-label": "x axis of the speed plots" },
    Object.entries(X_AXES).map(([k, a]) => h("option", { value: k, selected: k === view.x }, a.title)));
  const csvLink = h("a", { class: "btn small ghost", href: api.jobCsvUrl(jobId), download: `resistance_${jobId}.csv`, id: "res-result-csv", title: "Full result table from the API (GET /jobs/{id}/result.csv)" }, "⤓ result.csv");
  const jsonLink = h("a", { class: "btn small ghost", href: api.jobJsonUrl(jobId), download: `resistance_${jobId}.json`, title: "The result as JSON (GET /jobs/{id}/result.json)" }, "⤓ JSON");
  nodes.push(h("section", { class: "card res-toolbar" },
    h("div", { class: "res-summary" }, summaryLine(cases, params)),
    h("div", { class: "tools" }, h("label", { class: "inline" }, "x axis ", xSel), jsonLink, csvLink)));

  // Warnings summary (every distinct message, with the speeds it applies to).
  const wcard = warningsCard(cases);
  if (wcard) nodes.push(wcard);

  const fu = forceUnit(cases);
  const pu = powerUnit(cases);
  const shadeNote = (several ? `Shading: regimes of ${cases[0].label}. ` : "") + "Triangles mark speeds with warnings; hover for the text.";

  const powerCard = plotCard({ id: "res-power-plot", title: "Resistance and power", height: 420, subtitle: `Total resistance R_T (solid, left axis), effective power P_E = R_T·V (dashed) and delivered power P_D = P_E/η (dotted, right axis). ${shadeNote}` });
  const attCard = plotCard({ id: "res-attitude-plot", title: "Running trim and sinkage", height: 360, subtitle: "Trim τ of the keel, bow up + (left), with the porpoising limit τc; sinkage of G, down + (dashed, right)." });
  const compSel = several ? h("select", { id: "res-comp-case", "aria-label": "Craft shown" }, cases.map((c, i) => h("option", { value: String(i) }, c.label))) : null;
  const compCard = plotCard({ id: "res-components-plot", title: "Resistance components", height: 360, subtitle: "Stacked: pressure (lift-induced) drag, friction, spray, air and appendage drag; the line is the total used.", extraButtons: compSel ? [compSel] : [] });
  const porpCard = plotCard({ id: "res-porpoising-plot", title: "Porpoising (Savitsky 1964, Fig. 18)", height: 420, subtitle: "Critical trim τc vs √(CLβ/2) for the craft’s deadrise (dashed where off the published chart); operating points coloured by verdict, labelled with the speed." });
  nodes.push(powerCard.card, attCard.card, compCard.card, porpCard.card);
  plots.push(powerCard.plotEl, attCard.plotEl, compCard.plotEl, porpCard.plotEl);

  const drawSpeedPlots = () => Promise.all([
    drawPower(powerCard, cases, view.x, fu, pu),
    drawAttitude(attCard, cases, view.x),
    drawComponents(compCard, cases[compSel ? Number(compSel.value) : 0], view.x, fu),
  ]);
  const readies = [drawSpeedPlots(), drawPorpoising(porpCard, cases)];
  xSel.addEventListener("change", () => {
    view.x = xSel.value;
    drawSpeedPlots();
  });
  if (compSel) compSel.addEventListener("change", () => drawComponents(compCard, cases[Number(compSel.value)], view.x, fu));

  nodes.push(speedTable(cases, fu, pu));
  nodes.push(craftCard(cases, useCraft));
  return { nodes, plots, ready: Promise.all(readies) };
}

function summaryLine(cases, params) {
  const bits = [];
  const c0 = cases[0];
  const n = c0.n;
  const kn = arr(c0.speed_kn).filter(isNum);
  if (kn.length) bits.push(`${n} speed${n === 1 ? "" : "s"}, ${fmt(Math.min(...kn), { sig: 3 })}–${fmt(Math.max(...kn), { sig: 3 })} kn${cases.length > 1 ? ` (${c0.label})` : ""}`);
  if (params.water) bits.push(`${params.water} water`);
  if (isNum(params.efficiency)) bits.push(`η = ${fmt(params.efficiency, { sig: 3 })}`);
  if (params.friction_line) bits.push(params.friction_line === "ittc1957" ? "ITTC-1957 + ΔCF" : "Schoenherr + ΔCF");
  if (params.whisker_spray) bits.push("whisker spray");
  const nw = cases.reduce((s, c) => s + arr(c.warnings).filter((w) => arr(w).length).length, 0);
  const total = cases.reduce((s, c) => s + c.n, 0);
  return [
    h("strong", {}, cases.length > 1 ? `${cases.length} crafts compared` : c0.label), " · ", bits.join(" · "),
    nw ? h("span", { class: "warn-count" }, ` · ⚠ ${nw} of ${total} speed${total === 1 ? "" : "s"} with warnings`) : null,
  ];
}

function warningsCard(cases) {
  const groups = new Map();
  for (const c of cases) {
    for (const w of arr(c.craft_warnings)) {
      const key = `${c.label}|craft|${w}`;
      if (!groups.has(key)) groups.set(key, { text: w, c, idx: null });
    }
    arr(c.warnings).forEach((ws, i) => {
      for (const w of arr(ws)) {
        // Messages differing only in their numbers are one kind of warning.
        const key = `${c.label}|${String(w).replace(/-?\d+(\.\d+)?(e-?\d+)?/gi, "#")}`;
        const g = groups.get(key) || { text: w, texts: new Set(), c, idx: [] };
        g.texts.add(w);
        g.idx.push(i);
        groups.set(key, g);
      }
    });
  }
  if (!groups.size) return null;
  const items = [];
  for (const g of groups.values()) {
    let where = "";
    if (g.idx) {
      const kn = g.idx.map((i) => arr(g.c.speed_kn)[i]).filter(isNum);
      const all = g.idx.length === g.c.n;
      where = all ? `all ${g.c.n} speeds` : `${g.idx.length} speed${g.idx.length === 1 ? "" : "s"}${kn.length ? `: ${fmt(Math.min(...kn), { sig: 3 })}${kn.length > 1 ? `–${fmt(Math.max(...kn), { sig: 3 })}` : ""} kn` : ""}`;
    } else {
      where = "the craft";
    }
    const varied = g.texts && g.texts.size > 1;
    items.push(h("li", {},
      cases.length > 1 ? h("span", { class: "case-tag", style: `border-color:${g.c.color};color:${g.c.color}` }, g.c.label) : null,
      varied ? h("span", { class: "muted" }, "e.g. ") : null,
      h("span", { class: "wtext" }, g.text),
      h("span", { class: "muted" }, ` — ${where}`)));
  }
  return warningItemsCard("res-warnings", items, { label: "Validity warnings", sub: "Where the method is extrapolated or a speed has no solution; per speed in the table below." });
}

function speedTable(cases, fu, pu) {
  const rows = [];
  const several_ = cases.length > 1;
  for (const c of cases) {
    if (several_) rows.push(h("tr", { class: "group" }, h("th", { colspan: "14", scope: "rowgroup" }, h("span", { class: "swatch", style: `background:${c.color}` }), c.label)));
    for (let i = 0; i < c.n; i++) {
      const reg = arr(c.regime)[i];
      const por = arr(c.porpoising)[i];
      const ws = arr(arr(c.warnings)[i]);
      const rs = REGIMES[reg] || { badge: "na", text: reg };
      const ps = PORPOISING[por] || { badge: "na", text: por || DASH };
      const v = (key, k = 1, sig = 4) => (isNum(arr(c[key])[i]) ? fmt(arr(c[key])[i] * k, { sig }) : DASH);
      rows.push(h("tr", { class: `regime-${reg || "none"}`, "data-case": String(c.index), "data-i": String(i) },
        h("td", { class: "num" }, v("speed_kn", 1, 4)),
        h("td", { class: "num" }, v("speed_mps", 1, 4)),
        h("td", { class: "num" }, v("froude_length", 1, 3)),
        h("td", { class: "num" }, v("froude_volume", 1, 3)),
        h("td", {}, h("span", { class: `badge ${rs.badge}`, title: rs.text }, reg || DASH)),
        h("td", { class: "num" }, v("trim_deg", 1, 3)),
        h("td", { class: "num" }, v("lambda", 1, 3)),
        h("td", { class: "num" }, v("sinkage_m", 1, 3)),
        h("td", { class: "num" }, v("resistance_N", fu.k)),
        h("td", { class: "num" }, v("effective_power_W", pu.k)),
        h("td", { class: "num" }, v("delivered_power_W", pu.k)),
        h("td", { class: "num" }, v("critical_trim_deg", 1, 3)),
        h("td", {}, h("span", { class: `badge ${ps.badge}`, title: `margin τc − τ = ${v("porpoising_margin_deg", 1, 3)}°` }, ps.text)),
        h("td", { class: "num" }, ws.length ? h("span", { class: "wn" }, `⚠ ${ws.length}`) : h("span", { class: "muted" }, "none"))));
      if (ws.length) {
        rows.push(h("tr", { class: "wrow", "data-case": String(c.index), "data-i": String(i) },
          h("td", { colspan: "14" }, h("ul", { class: "wlist" }, ws.map((w) => h("li", {}, w))))));
      }
    }
  }
  return h("section", { class: "card", id: "res-table-card" },
    h("div", { class: "card-head" }, h("div", {}, h("h3", {}, "Per speed"),
      h("div", { class: "sub" }, "Regime by the volume Froude number Fn∇; porpoising by Savitsky’s Fig. 18 (off the chart: outside its fitted range)."))),
    h("div", { class: "table-wrap" },
      h("table", { class: "data res-table", id: "res-table" },
        h("thead", {}, h("tr", {},
          h("th", { class: "num" }, "V [kn]"), h("th", { class: "num" }, "V [m/s]"), h("th", { class: "num" }, "Fn"), h("th", { class: "num" }, "Fn∇"),
          h("th", {}, "Regime"), h("th", { class: "num" }, "τ [deg]"), h("th", { class: "num", title: "mean wetted length / beam" }, "λ"),
          h("th", { class: "num", title: "of G, down +" }, "sinkage [m]"),
          h("th", { class: "num" }, `R_T [${fu.unit}]`), h("th", { class: "num" }, `P_E [${pu.unit}]`), h("th", { class: "num" }, `P_D [${pu.unit}]`),
          h("th", { class: "num" }, "τc [deg]"), h("th", {}, "Porpoising"), h("th", { class: "num" }, "Warnings"))),
        h("tbody", {}, rows))));
}

const CRAFT_ROWS = [
  ["displacement_kg", "Δ displacement", "kg"],
  ["lcg_m", "LCG from the transom", "m"],
  ["vcg_m", "VCG above the keel", "m"],
  ["chine_beam_m", "b chine beam", "m"],
  ["deadrise_deg", "β deadrise", "deg"],
  ["length_m", "L waterline length", "m"],
  ["thrust_angle_deg", "ε thrust angle", "deg"],
  ["thrust_offset_m", "f thrust offset", "m"],
  ["static_draft_at_lcg_m", "Draft at the LCG at rest", "m"],
  ["transom_area_m2", "Immersed transom area", "m²"],
  ["half_entrance_angle_deg", "Half entrance angle", "deg"],
  ["frontal_area_m2", "Frontal area (air)", "m²"],
];

function craftCard(cases, useCraft) {
  const head = h("tr", {}, h("th", {}, "Savitsky input"), cases.map((c) => h("th", { class: "num" }, c.label)), h("th", {}, "Unit"));
  const body = CRAFT_ROWS.filter(([k]) => cases.some((c) => c.craft && c.craft[k] !== undefined && c.craft[k] !== null)).map(([k, label, unit]) =>
    h("tr", { "data-key": k }, h("th", { scope: "row" }, label), cases.map((c) => h("td", { class: "num" }, fmt(c.craft ? c.craft[k] : null))), h("td", { class: "unit" }, unit)));
  const notes = cases.filter((c) => c.craft && arr(c.craft.derived_from_hull).length);
  const buttons = useCraft ? cases.map((c) => (c.craft ? h("button", { type: "button", class: "btn small ghost", title: "Fill the form's “Savitsky’s inputs” mode with these values", onclick: () => useCraft(c.craft) }, `Use ${cases.length > 1 ? c.label : "these"} as direct inputs`) : null)) : [];
  return h("section", { class: "card", id: "res-craft" },
    h("div", { class: "card-head" }, h("div", {}, h("h3", {}, "Craft used"), h("div", { class: "sub" }, "Savitsky’s inputs as the API used them; for a hull, derived from its lines and loading.")),
      h("div", { class: "tools" }, buttons)),
    h("div", { class: "table-wrap" }, h("table", { class: "data craft-table", id: "res-craft-table" }, h("thead", {}, head), h("tbody", {}, body))),
    notes.length ? h("details", { class: "more" }, h("summary", {}, "How the inputs were derived from the hull"),
      notes.map((c) => h("div", {}, cases.length > 1 ? h("strong", {}, c.label) : null, h("ul", { class: "warnings" }, arr(c.craft.derived_from_hull).map((n) => h("li", {}, n)))))) : null);
}

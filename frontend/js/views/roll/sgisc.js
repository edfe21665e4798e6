// sgisc_parametric_roll: the IMO MSC.1/Circ.1627 parametric-roll criteria, levels 1 and 2.

import { h, fmt, DASH, isNum, particulars } from "../../core/ui.js";
import { schemaField, readSchemaFields, fillSchemaFields } from "../../forms/schema.js";
import { fnToMps } from "../../core/units.js";
import { arr, num, speedField, warningsCard, badge, isScalar, colHead, cellOf, dictTable, verdictClass, readSpeedInto, rollAnalysis } from "./common.js";

// ---------- IMO SGISC parametric roll ----------

export function buildSgisc(shared) {
  const { geo } = shared;
  const L = geo.L;
  const speed = speedField({ id: "rl-sg-speed", fieldName: "params.speed_mps", mps: isNum(L) ? fnToMps(0.2, L) : 0, L, unit: geo.model ? "mps" : "kn", hint: "service speed Vs" });
  // Every field but the speed is built from the kind's params schema (units, bounds, defaults, choices).
  const schema = shared.schemas.sgisc_parametric_roll;
  const bkF = schemaField(schema, "bilge_keel_area_m2", { id: "rl-sg-bk", label: "Bilge keel area Ak (total)", hint: "Both keels; 0 if none." });
  const sharpF = schemaField(schema, "sharp_bilge", { id: "rl-sg-sharp", label: "Sharp bilge (R_PR = 1.87)" });
  const c2F = schemaField(schema, "c2", { id: "rl-sg-c2", label: "Level 2, second check C2",
    choices: { bisection: "bisection on the wave height (fast)", full: "every scatter cell (minutes)", skip: "skip" } });
  const tphiF = schemaField(schema, "roll_period_s", { id: "rl-sg-tphi", label: "Roll period Tφ (optional)", placeholder: "IS Code: 2CB/√GM" });
  const lenF = schemaField(schema, "length_m", { id: "rl-sg-length", label: "L (optional)", placeholder: "L_pp of the hull" });
  const dfullF = schemaField(schema, "full_load_draft_m", { id: "rl-sg-dfull", label: "Full-load draft d_full (optional)", placeholder: "the loading's draft" });
  const fields = [bkF, sharpF, c2F, tphiF, lenF, dfullF];
  const submit = h("button", { type: "submit", class: "btn primary", id: "rl-sg-submit" }, "Assess");
  const form = h("form", { class: "form compact rl-form", id: "rl-sg-form", novalidate: true },
    h("div", { class: "row four" }, speed.el, bkF, sharpF, c2F),
    h("div", { class: "row four" }, tphiF, lenF, dfullF, h("div", {})),
    h("div", { class: "actions" }, submit, h("span", { class: "hint" }, "Level 1 (ΔGM1/GM against R_PR); if vulnerable, Level 2: C1 over 16 wave cases and C2 by 1-DOF roll simulations in head and following seas.")),
    h("div", { class: "form-error", role: "alert", hidden: true }));
  function collect(params) {
    // Level 2's C2 simulates with Ikeda's damping: the ship card's bilge keels go with it.
    const dm = shared.ship.collectDamping();
    if (dm && dm.bilge_keels) params.bilge_keels = dm.bilge_keels;
    const ok = readSpeedInto(speed, params);
    return readSchemaFields(params, fields) && ok;
  }
  function fill(p) {
    if (isNum(p.speed_mps)) speed.set(p.speed_mps);
    fillSchemaFields(p, fields);
  }
  return rollAnalysis({
    shared, prefix: "rl-sg", title: "IMO SGISC parametric roll", kind: "sgisc_parametric_roll", usesDamping: false, form, submit, collect, fill, render: renderSgisc,
    sub: "Second generation intact stability criteria, parametric rolling (IMO MSC.1/Circ.1627 §2.4), Levels 1 and 2.",
    empty: ["No assessment yet", "Set the service speed and the bilge keels and press “Assess”. The ship card's loading is used; Level 2's roll simulations use Ikeda's damping (with the ship card's bilge keels, if any), not given B1, B2."],
  });
}

function renderSgisc(res) {
  const nodes = [];
  const rows = arr(res.rows);
  nodes.push(h("section", { class: `card verdict ${verdictClass(res.verdict)}`, id: "rl-sg-verdict" },
    h("strong", {}, `Parametric rolling: ${res.verdict || DASH}`),
    h("span", { class: "muted" }, `${res.level_decided ? ` · decided at Level ${res.level_decided}` : res.verdict ? " · Level 2 not run" : ""}${res.standard ? ` · ${res.standard}` : ""}`)));
  const wc = warningsCard("rl-sg-warnings", res.warnings, "Of the assessment and its inputs.");
  if (wc) nodes.push(wc);
  if (rows.length) {
    nodes.push(h("section", { class: "card", id: "rl-sg-rows-card" }, h("h3", {}, "Criteria"),
      h("div", { class: "sub" }, "A ship is not vulnerable to parametric rolling when Level 1 passes, or at Level 2 when either check passes; a failed Level 1 only sends it to Level 2."
        + (res.c2_method ? ` Second check C2: ${res.c2_method}.` : "")),
      h("div", { class: "table-wrap" }, h("table", { class: "data criteria", id: "rl-sg-table" },
        h("thead", {}, h("tr", {}, h("th", {}, "Criterion"), h("th", { class: "num" }, "Value"), h("th", { class: "num" }, "Limit"), h("th", {}, "Unit"), h("th", {}, "Result"))),
        h("tbody", {}, rows.map((r) => h("tr", { class: r.pass === true ? "pass" : r.pass === false ? "fail" : null, "data-criterion": r.id || null },
          h("td", {}, r.title || r.id || "", r.id && r.title ? h("div", { class: "note" }, h("code", {}, r.id)) : null,
            r.note || r.method ? h("div", { class: "note" }, [r.note, r.method ? `ΔGM1 by the ${String(r.method).replace(/_/g, " ")} method` : null].filter(Boolean).join(" · ")) : null),
          h("td", { class: "num" }, typeof r.value === "string" ? r.value : fmt(r.value)),
          h("td", { class: "num" }, typeof r.limit === "string" ? r.limit : fmt(r.limit)),
          h("td", { class: "unit" }, r.unit === "-" ? "–" : r.unit || ""),
          h("td", {}, r.pass === true ? h("span", { class: "badge pass" }, "pass") : r.pass === false ? h("span", { class: "badge fail" }, "fail") : h("span", { class: "badge na" }, "n/a")))))))));
  }
  // Every other list of dicts (wave cases, C2 terms, GM by crest...) as a table.
  const seen = new Set(["rows"]);
  const tables = [];
  const walk = (obj, path, depth) => {
    if (!obj || typeof obj !== "object" || depth > 3) return;
    for (const [k, v] of Object.entries(obj)) {
      const p = path ? `${path}.${k}` : k;
      if (seen.has(p) || k === "gm_by_crest") continue;
      if (Array.isArray(v) && v.length && v.every((x) => x && typeof x === "object" && !Array.isArray(x))) tables.push([p, v]);
      else if (v && typeof v === "object" && !Array.isArray(v)) walk(v, p, depth + 1);
    }
  };
  walk(res, "", 0);
  const TITLES = { "level1.wave_gm": "Level 1: GM on the wave λ = L at each crest position", "level2.c1.rows": "Level 2, first check C1: wave cases", "level2.c2.terms": "Level 2, second check C2: speed and heading terms" };
  for (const [p, list] of tables) {
    nodes.push(h("section", { class: "card" }, h("h3", {}, TITLES[p] || p.replace(/\./g, " › ").replace(/_/g, " ")), dictTable(`rl-sg-${p.replace(/[^a-z0-9]+/gi, "-")}`, list)));
  }
  // Scalars of level 1 and 2 (values, particulars) in collapsed tables.
  const kv = (title, obj, id, raw = false) => {
    const ents = Object.entries(obj || {}).filter(([, v]) => isScalar(v));
    if (!ents.length) return null;
    return h("details", { class: "more" }, h("summary", {}, title), h("table", { class: "kv rl-kv", id },
      h("tbody", {}, ents.map(([k, v]) => h("tr", {}, h("th", { scope: "row" }, raw ? k : colHead(k)), h("td", { class: typeof v === "string" && v.length > 30 ? "txt" : "num" }, cellOf(v, k)))))));
  };
  const l1 = res.level1 || {};
  const l2 = res.level2 || {};
  const more = [kv("Level 1: every intermediate value", l1.values, "rl-sg-l1-values"), kv("Ship particulars used", l1.particulars, "rl-sg-particulars"),
    kv("Level 2 first check", l2.c1, "rl-sg-c1"), kv("Level 2 second check", l2.c2, "rl-sg-c2"), kv("Constants and how far each was verified", res.constants, "rl-sg-constants", true)].filter(Boolean);
  if (more.length || arr(res.notes).length) {
    nodes.push(h("section", { class: "card", id: "rl-sg-details" }, h("h3", {}, "Details"), more,
      arr(res.notes).length ? h("details", { class: "more" }, h("summary", {}, "Choices where the Circular is not followed or not known"), h("ul", { class: "warnings" }, arr(res.notes).map((n) => h("li", {}, n)))) : null));
  }
  return { nodes, plots: [], ready: Promise.resolve() };
}

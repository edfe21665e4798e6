// What the roll view's analysis cards share: the remembered jobs, form helpers, the roll case,
// the encounter relations the forms use for hints, summary boxes and tables.

import { api } from "../../core/api.js";
import { h, fmt, DASH, field, markField, numVal, inputValue, isNum, designDraft, particulars, inp, r3, clearErrors, busyOf, formCard, placeholderCard, warningItemsCard } from "../../core/ui.js";
import { COLORS } from "../../core/plots.js";
import { sectionsOf } from "../../core/hull.js";
import { mpsToFn, KNOT } from "../../core/units.js";

export const RAD = 180 / Math.PI;

const STORE = "hullab.roll.last";

export const arr = (v) => (Array.isArray(v) ? v : []);

export const num = (v) => (isNum(v) ? v : null);

export function remember(hullId, kind, jobId) {
  try {
    const all = JSON.parse(localStorage.getItem(STORE) || "{}");
    all[hullId] = { ...(all[hullId] || {}), [kind]: jobId };
    localStorage.setItem(STORE, JSON.stringify(all));
  } catch (e) {
    /* private mode: nothing remembered */
  }
}

export function recall(hullId) {
  try {
    return (JSON.parse(localStorage.getItem(STORE) || "{}") || {})[hullId] || {};
  } catch (e) {
    return {};
  }
}

export function forget(hullId, kind) {
  try {
    const all = JSON.parse(localStorage.getItem(STORE) || "{}");
    if (all[hullId]) delete all[hullId][kind];
    localStorage.setItem(STORE, JSON.stringify(all));
  } catch (e) {
    /* ignore */
  }
}

export function revealErrors(section) {
  const errs = [...document.querySelectorAll(".rl-grid .field-error")];
  errs.forEach((e) => {
    const d = e.closest("details");
    if (d) d.open = true;
  });
  const first = errs.find((e) => section.contains(e)) || errs[0];
  if (first && first.scrollIntoView) first.scrollIntoView({ block: "center" });
}

/** Job id, loading used, links: the first line of every result. */
export function jobBar(job, jobId, a, shared) {
  const p = (job && job.params) || {};
  const ld = p.loading || (p.ship && p.ship.loading) || null;
  const bits = [];
  if (ld) {
    if (isNum(ld.draft_m)) bits.push(`T ${fmt(ld.draft_m)} m`);
    if (isNum(ld.displacement_kg)) bits.push(`Δ ${fmt(ld.displacement_kg / 1000)} t`);
    if (isNum(ld.KG_m)) bits.push(`KG ${fmt(ld.KG_m)} m`);
    if (isNum(ld.kxx_m)) bits.push(`kxx ${fmt(ld.kxx_m)} m`);
  }
  const dmp = p.damping ? `damping given (B1 ${fmt(p.damping.B1 ?? 0)}, B2 ${fmt(p.damping.B2 ?? 0)}, B3 ${fmt(p.damping.B3 ?? 0)})` : (ld && a.usesDamping ? "Ikeda damping" : null);
  if (dmp) bits.push(dmp);
  return h("div", { class: "rl-jobbar" },
    h("span", { class: "muted" }, `${a.title} · job `, h("code", {}, String(jobId)), bits.length ? ` · ${bits.join(" · ")}` : ""),
    h("span", { class: "tools" },
      h("a", { class: "btn small ghost", href: api.jobJsonUrl(jobId), download: `${job.kind}_${jobId}.json`, title: "The result as JSON (GET /jobs/{id}/result.json)" }, "⤓ JSON"),
      h("a", { class: "btn small ghost", href: api.jobCsvUrl(jobId), download: `${job.kind}_${jobId}.csv`, title: "The result table from the API (GET /jobs/{id}/result.csv)" }, "⤓ result.csv")));
}

// ---------- geometry ----------

export function geometry(hull) {
  const p = particulars(hull);
  const md = (hull && hull.metadata) || {};
  const mp = md.particulars || {};
  const secs = sectionsOf(hull);
  const xs = secs.map((s) => s.x);
  const hs = hull.hydrostatics && typeof hull.hydrostatics === "object" ? hull.hydrostatics : {};
  const L = isNum(p.L) ? p.L : isNum(mp.L_m) ? mp.L_m : isNum(hs.lwl_m) ? hs.lwl_m : xs.length ? Math.max(...xs) - Math.min(...xs) : null;
  const B = isNum(p.B) ? p.B : isNum(mp.B_m) ? mp.B_m : secs.length ? 2 * Math.max(...secs.flatMap((s) => s.y)) : null;
  const D = isNum(p.D) ? p.D : isNum(mp.D_m) ? mp.D_m : null;
  return { L, B, D, T: designDraft(hull), model: isNum(L) && L < 30 };
}

// ---------- small form helpers ----------

export { parseList } from "../../core/ui.js";

/** Read a numeric input: {v} (null when empty) or {err} (the message is put under the field). */
export function readNum(f, label, { required = false } = {}) {
  const input = inp(f);
  const v = numVal(input);
  if (Number.isNaN(v)) {
    markField(f, `${label}: not a number: '${input.value}'`);
    return { err: true };
  }
  if (required && v === null) {
    markField(f, `${label}: required`);
    return { err: true };
  }
  return { v };
}

/** A speed input with its unit (kn or m/s) and a hint with the other unit and Fn. */
export function speedField({ id, fieldName, label = "Speed", mps = 0, L, unit = "kn", hint = "" }) {
  const f = field({ label, name: "speed", id, field: fieldName, min: 0 });
  const input = inp(f);
  const sel = h("select", { id: `${id}-unit`, "aria-label": "Speed unit" }, h("option", { value: "kn", selected: unit === "kn" }, "kn"), h("option", { value: "mps", selected: unit === "mps" }, "m/s"));
  const wrap = h("div", { class: "with-unit" });
  input.replaceWith(wrap);
  wrap.append(input, sel);
  const hintEl = h("div", { class: "hint", id: `${id}-hint` });
  f.append(hintEl);
  const toMps = (v, u = sel.value) => (u === "kn" ? v * KNOT : v);
  const fromMps = (v, u = sel.value) => (u === "kn" ? v / KNOT : v);
  let last = sel.value;
  const api_ = {
    el: f,
    input,
    sel,
    /** m/s, null when empty, NaN when not a number. */
    mps() {
      const v = numVal(input);
      return v === null || Number.isNaN(v) ? v : Number(toMps(v).toPrecision(10));
    },
    set(v) {
      input.value = isNum(v) ? inputValue(Number(fromMps(v).toPrecision(5))) : "";
      update();
    },
    update,
  };
  function update() {
    const v = api_.mps();
    const fn = isNum(v) && isNum(L) && L > 0 ? mpsToFn(v, L) : null;
    const other = sel.value === "kn" ? `${fmt(v, { sig: 4 })} m/s` : `${fmt(v / KNOT, { sig: 4 })} kn`;
    hintEl.textContent = isNum(v) ? `= ${other}${isNum(fn) ? ` · Fn ${fmt(fn, { sig: 3 })}` : ""}${hint ? ` · ${hint}` : ""}` : hint;
  }
  input.addEventListener("input", update);
  sel.addEventListener("change", () => {
    const v = numVal(input);
    if (isNum(v)) input.value = inputValue(Number(fromMps(toMps(v, last)).toPrecision(5)));
    last = sel.value;
    update();
  });
  api_.set(mps);
  return api_;
}

/**
 * One analysis of the roll view as index.js runs it: its section (``prefix`` is the id, the title,
 * ``sub`` and the form), the placeholder (``empty``: [title, text]) shown before a run, the submit
 * button's busy state, and the form's submission of a ``kind`` job. Its params start from the ship
 * card's roll case (with the given damping only where the analysis ``usesDamping``; none with
 * ``shipCase: false``); ``collect(params)`` adds the card's fields and returns false if one is bad.
 * ``render(res, job, shared)`` draws a result. The rest (fill, resolve, …) passes through.
 */
export function rollAnalysis({ shared, shipCase = true, prefix, title, kind, sub, form, submit, empty, collect, render, ...rest }) {
  const a = {
    prefix, title, kinds: [kind], form,
    section: h("section", { class: "rl-section", id: prefix }, formCard(title, sub, form)),
    placeholder: placeholderCard(...empty),
    busy: busyOf(submit),
    ...rest,
    render: (res, job) => render(res, job, shared),
  };
  form.addEventListener("submit", (ev) => {
    ev.preventDefault();
    clearErrors(form);
    const base = shipCase ? rollCase(shared, { damping: a.usesDamping }) : {};
    const params = { ...(base || {}) };
    if (collect(params) && base) a.submit({ kind, params }); // a.submit: index.js, with the job runner
    else revealErrors(a.section);
  });
  return a;
}

/** The result's warnings, each distinct message once. */
export function warningsCard(id, list, sub) {
  const uniq = [...new Set(arr(list).map((w) => (typeof w === "string" ? w : (w && (w.message || JSON.stringify(w))) || "")).filter(Boolean))];
  if (!uniq.length) return null;
  return warningItemsCard(id, uniq.map((w) => h("li", {}, w)), { sub, shown: 6 });
}

/** A quantity/value/unit table from rows [key, label, value, unit, title?]. */
export function qtyTable(id, rows, caption) {
  return h("table", { class: "kv rl-kv", id },
    caption ? h("caption", {}, caption) : null,
    h("thead", {}, h("tr", {}, h("th", { scope: "col" }, "Quantity"), h("th", { scope: "col", class: "num" }, "Value"), h("th", { scope: "col" }, "Unit"))),
    h("tbody", {}, rows.filter(Boolean).map(([key, label, value, unit, title]) => h("tr", { "data-key": key, "data-value": isNum(value) ? String(value) : null },
      h("th", { scope: "row", title: title || null }, label),
      h("td", { class: "num" }, typeof value === "string" || value instanceof Node ? value : fmt(value)),
      h("td", { class: "unit" }, unit || "")))));
}

export const AXIS = {
  gridcolor: COLORS.grid, zerolinecolor: "#b9c2cc", linecolor: "#9aa5b1", ticks: "outside", tickcolor: "#9aa5b1",
  mirror: true, showline: true, automargin: true,
};

/** The ship part of a roll case (hull, loading, water, damping) or null (errors marked). */
export function rollCase(shared, { damping = true } = {}) {
  const ld = shared.ship.collectLoading();
  const dm = damping ? shared.ship.collectDamping() : {};
  if (!ld || !dm) return null;
  return { hull_id: numericId(shared.hull.id), loading: ld.loading, water: ld.water, ...dm };
}

function numericId(id) {
  const n = Number(id);
  return Number.isInteger(n) ? n : id;
}

// ---------- waves ----------

/** Deep-water regular wave of length λ met at speed U and heading β (180° head seas). */

/** Speed at which a regular wave of length λ is met at ωe = ratio·ωφ (null if not reachable). */

/** ωφ known on this page: the latest simulation or decay result, else the hull's published period. */
export function knownOmegaPhi(shared) {
  for (const kind of ["roll_decay", "roll_simulation"]) {
    const j = shared.last[kind];
    const jp = (j && j.params) || {};
    if (!shared.ship.sameLoading(jp.loading, jp.water)) continue;
    const w = j && j.result ? modelInfo(j.result).omega_phi_radps : null;
    if (isNum(w) && w > 0) return { w, how: `ωφ = ${fmt(w, { sig: 4 })} rad/s of the last ${kind === "roll_decay" ? "roll decay" : "simulation"}` };
  }
  const md = (shared.hull && shared.hull.metadata) || {};
  const pub = md.published && md.published.roll_period_s;
  const name = shared.ship.presetName && shared.ship.presetName();
  if (pub && typeof pub === "object" && name && isNum(pub[name])) {
    return { w: (2 * Math.PI) / pub[name], how: `ωφ = 2π/${fmt(pub[name])} s, the published roll period of the “${name}” condition` };
  }
  return null;
}

// ---------- time-domain simulation ----------

export const WAVE_TYPES = [["none", "Calm water"], ["regular", "Regular wave"], ["jonswap", "JONSWAP sea (long-crested)"]];

export function summaryBox(items, cls = "") {
  return h("div", { class: `rl-summary ${cls}` }, items.filter(Boolean).map(([k, v, u, x, id]) => h("div", { class: "bal-item", id: id || null },
    h("div", { class: "k" }, k), h("div", { class: "v" }, v, u ? h("span", { class: "u" }, ` ${u}`) : null), x ? h("div", { class: "x" }, x) : null)));
}

export function badge(v, yes = "unstable", no = "stable") {
  if (v === true) return h("span", { class: "badge fail" }, yes);
  if (v === false) return h("span", { class: "badge pass" }, no);
  return h("span", { class: "badge na" }, "n/a");
}

/** The model facts of a simulation/decay result: 1-DOF keys at the top level, 3-DOF under "info". */
export function modelInfo(res) {
  const info = res.info && typeof res.info === "object" ? { ...res, ...res.info } : { ...res };
  if (!isNum(info.gm_m) && isNum(info.GM_T_m)) info.gm_m = info.GM_T_m;
  if (!isNum(info.roll_period_s) && isNum(info.natural_period_roll_s)) info.roll_period_s = info.natural_period_roll_s;
  if (!isNum(info.omega_phi_radps) && isNum(info.omega_roll_radps)) info.omega_phi_radps = info.omega_roll_radps;
  return info;
}

/** The model table's damping rows: B1, B2, B3 (labelled per model) and where they came from. */
function dampingRows(d, [b1, b2, b3]) {
  return [
    ["B1", b1, d.B1_Nms_per_rad, "N·m·s/rad"],
    ["B2", b2, d.B2_Nms2_per_rad2, "N·m·s²/rad²"],
    ["B3", b3, d.B3_Nms3_per_rad3, "N·m·s³/rad³"],
    ["damping_source", "Damping from", d.source === "ikeda" ? `Ikeda at ${fmt(d.reference_amplitude_deg, { sig: 3 })}°, ${fmt(d.reference_omega_radps, { sig: 4 })} rad/s` : (d.source || DASH), ""],
  ];
}

export function modelCard(info, res) {
  const d = info.damping || {};
  const three = info.model === "3dof" || res.model === "3dof";
  const rows = three ? [
    ["GM_T_m", "GMT (hydrostatics)", info.GM_T_m, "m"],
    ["GM_L_m", "GML", info.GM_L_m, "m"],
    ["natural_period_roll_s", "Natural roll period", info.natural_period_roll_s, "s"],
    ["natural_period_heave_s", "Natural heave period", info.natural_period_heave_s, "s"],
    ["natural_period_pitch_s", "Natural pitch period", info.natural_period_pitch_s, "s"],
    ["I44_kgm2", "I44 = m kxx²", info.I44_kgm2, "kg·m²"],
    ["A44_kgm2", `A44${info.A44_source ? ` (${String(info.A44_source).replace(/_/g, " ")})` : ""}`, info.A44_kgm2, "kg·m²"],
    ["kyy_m", "kyy used", info.kyy_m, "m"],
    ["A33_kg", "A33", info.A33_kg, "kg"],
    ["A55_kgm2", "A55", info.A55_kgm2, "kg·m²"],
    ["B33_Nspm", "B33", info.B33_Nspm, "N·s/m"],
    ["B55_Nms_per_rad", "B55", info.B55_Nms_per_rad, "N·m·s/rad"],
    ...dampingRows(d, ["Roll damping B1", "Roll damping B2", "Roll damping B3"]),
    ["radiation", "Radiation forces", info.radiation || DASH, ""],
    ["dt_s", "Time step", info.dt_s, "s"],
  ].filter((r) => r[2] !== undefined && r[2] !== null) : [
    ["gm_m", "GM (calm water, from the GZ slope)", info.gm_m, "m"],
    ["roll_period_s", "Natural roll period Tφ", info.roll_period_s, "s"],
    ["omega_phi_radps", "Natural roll frequency ωφ", info.omega_phi_radps, "rad/s"],
    ["I44_kgm2", "Roll inertia I44 = m kxx²", info.I44_kgm2, "kg·m²"],
    ["A44_kgm2", "Added roll inertia A44", info.A44_kgm2, "kg·m²"],
    ["weight_N", "Weight W", info.weight_N, "N"],
    ["zeta_at_5deg", "Damping ratio ζ at 5°", info.zeta_at_5deg, "–"],
    ...dampingRows(d, ["Damping B1 (linear)", "Damping B2 (quadratic)", "Damping B3 (cubic)"]),
    ["dt_s", "Time step", info.dt_s, "s"],
  ].filter((r) => r[2] !== undefined);
  const comps = d.components_Nms_per_rad && typeof d.components_Nms_per_rad === "object" ? d.components_Nms_per_rad : null;
  const nd = d.nondimensional && typeof d.nondimensional === "object" ? d.nondimensional : {};
  const gv = info.restoring && info.restoring.gm_variation;
  return h("section", { class: "card", id: "rl-sim-model-card" },
    h("div", { class: "card-head" }, h("div", {}, h("h3", {}, three ? "Model (3-DOF)" : "Model (1-DOF)"), h("div", { class: "sub" }, "Inertia, restoring and damping the simulation used."))),
    h("div", { class: "grid two rl-two" },
      qtyTable("rl-sim-info", rows),
      h("div", {},
        comps ? h("table", { class: "data res-table", id: "rl-sim-ikeda" },
          h("caption", {}, "Ikeda components (equivalent linear at the reference amplitude)"),
          h("thead", {}, h("tr", {}, h("th", {}, "Component"), h("th", { class: "num" }, "B [N·m·s/rad]"), h("th", { class: "num" }, "B̂ = B/(ρ∇B²)·√(B/2g) [–]"))),
          h("tbody", {}, Object.entries(comps).map(([k, v]) => h("tr", { class: k === "total" ? "rl-total" : null }, h("td", {}, k.replace(/_/g, " ")), h("td", { class: "num" }, fmt(v)), h("td", { class: "num" }, fmt(nd[k])))))) : null,
        gv && arr(gv.height_m).length ? h("table", { class: "data res-table", id: "rl-sim-gmvar" },
          h("caption", {}, `GM on the wave (λ = ${fmt(info.restoring.wave_length_m)} m), over the crest positions`),
          h("thead", {}, h("tr", {}, h("th", { class: "num" }, "H [m]"), h("th", { class: "num" }, "GM mean [m]"), h("th", { class: "num" }, "GM min [m]"), h("th", { class: "num" }, "GM max [m]"), h("th", { class: "num" }, "ΔGM [m]"))),
          h("tbody", {}, arr(gv.height_m).map((H, i) => h("tr", {}, h("td", { class: "num" }, fmt(H)), h("td", { class: "num" }, fmt(arr(gv.gm_mean_m)[i])),
            h("td", { class: "num" }, fmt(arr(gv.gm_min_m)[i])), h("td", { class: "num" }, fmt(arr(gv.gm_max_m)[i])), h("td", { class: "num" }, fmt(arr(gv.delta_gm_m)[i])))))) : null)));
}

export function numValOf(text, unit) {
  const v = Number(String(text).trim().replace(",", "."));
  if (String(text).trim() === "" || !Number.isFinite(v)) return 0;
  return unit === "kn" ? v * KNOT : v;
}

export const isScalar = (v) => v === null || ["number", "string", "boolean"].includes(typeof v);

/** Column header of a result key: label and the unit its suffix names. */
export function colHead(k) {
  const m = /^(.*?)_(m2|m3|m4|mps|radps|deg|m|s|kg|n)$/.exec(k);
  const units = { m2: "m²", m3: "m³", m4: "m⁴", mps: "m/s", radps: "rad/s", deg: "deg", m: "m", s: "s", kg: "kg", n: "N" };
  return m ? `${m[1].replace(/_/g, " ")} [${units[m[2]]}]` : k.replace(/_/g, " ");
}

export function cellOf(v, key = "") {
  if (typeof v === "boolean") {
    if (/^(pass|passed)$/.test(key)) return h("span", { class: `badge ${v ? "pass" : "fail"}` }, v ? "pass" : "fail");
    if (/^(vulnerable|unstable|capsized)$/.test(key)) return h("span", { class: `badge ${v ? "fail" : "pass"}` }, v ? "yes" : "no");
    return v ? "yes" : "no";
  }
  if (typeof v === "string") return v;
  if (Number.isInteger(v) && Math.abs(v) < 1e6) return String(v);
  return fmt(v);
}

/** A table of a list of dicts: one column per scalar key. */
export function dictTable(id, list, caption) {
  const keys = [];
  for (const r of list) for (const [k, v] of Object.entries(r || {})) if (isScalar(v) && !keys.includes(k)) keys.push(k);
  return h("div", { class: "table-wrap" }, h("table", { class: "data res-table", id },
    caption ? h("caption", {}, caption) : null,
    h("thead", {}, h("tr", {}, keys.map((k) => h("th", { class: typeof list[0][k] === "number" ? "num" : null }, colHead(k))))),
    h("tbody", {}, list.map((r) => h("tr", {}, keys.map((k) => h("td", { class: typeof r[k] === "number" ? "num" : typeof r[k] === "string" && r[k].length > 30 ? "txt" : null }, cellOf(r[k], k))))))));
}

export function verdictClass(v) {
  const s = String(v || "").toLowerCase();
  if (s.startsWith("not vulnerable") || s === "pass") return "pass";
  if (s.startsWith("vulnerable") || s === "fail") return "fail";
  return "na";
}

/** Read each [field, key, label(, target)] into ``target`` (default ``params``); false if any is bad. */
export function readNumsInto(params, specs) {
  let ok = true;
  for (const [f, k, label, target] of specs) {
    const r = readNum(f, label);
    if (r.err) ok = false;
    else if (r.v !== null) (target || params)[k] = r.v;
  }
  return ok;
}

/** Put each [field, key, default] of ``params`` into its input (the inverse of readNumsInto): blank
 * when neither is a number, or, with ``keep``, left as it is when ``params`` has no number. */
export function fillNums(params, specs, { keep = false } = {}) {
  for (const [f, k, dflt] of specs) if (!keep || isNum(params[k])) inp(f).value = inputValue(params[k] ?? dflt);
}

/** The speed field into ``target.speed_mps`` (left out when blank); false if it is not a number. */
export function readSpeedInto(speed, target) {
  const u = speed.mps();
  if (Number.isNaN(u)) {
    markField(speed.el, `Speed: not a number: '${speed.input.value}'`);
    return false;
  }
  if (u !== null) target.speed_mps = u;
  return true;
}

export { inp, r3 };

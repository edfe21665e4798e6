// DOM, number formatting, units and form-error helpers shared by the views.

/** h("div", {class: "x", onclick: fn}, child, "text", [more]) -> Element */
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k === "class") el.className = v;
    else if (k === "dataset") Object.assign(el.dataset, v);
    else if (k.startsWith("on") && typeof v === "function") el.addEventListener(k.slice(2), v);
    else if (k === "html") el.innerHTML = v;
    else if (v === true) el.setAttribute(k, "");
    else el.setAttribute(k, String(v));
  }
  append(el, children);
  return el;
}

function append(el, children) {
  for (const c of children) {
    if (c === undefined || c === null || c === false) continue;
    if (Array.isArray(c)) append(el, c);
    else el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
}

export function clear(el) {
  while (el.firstChild) el.removeChild(el.firstChild);
  return el;
}

export const DASH = "—";

export function isNum(v) {
  return typeof v === "number" && Number.isFinite(v);
}

/** Engineering number: 4 significant digits, grouped thousands, "—" for null/NaN. */
export function fmt(v, { sig = 4, maxFrac } = {}) {
  if (v === null || v === undefined) return DASH;
  if (typeof v === "boolean") return v ? "yes" : "no";
  if (typeof v === "string") {
    if (v.trim() === "" ) return DASH;
    const n = Number(v);
    if (!Number.isFinite(n)) return v;
    v = n;
  }
  if (typeof v !== "number" || !Number.isFinite(v)) return DASH;
  if (v === 0 || Math.abs(v) < 1e-10) return "0"; // round-off (e.g. TCB 1e-17 m) is zero
  const a = Math.abs(v);
  if (a >= 10 ** sig) return Math.round(v).toLocaleString("en-US");
  if (a < 1e-3) return v.toExponential(Math.max(sig - 2, 1));
  const digits = Math.max(0, sig - 1 - Math.floor(Math.log10(a)));
  const frac = maxFrac === undefined ? digits : Math.min(digits, maxFrac);
  return v.toLocaleString("en-US", { minimumFractionDigits: frac, maximumFractionDigits: frac });
}

/** A compact input value: up to 6 significant digits without trailing zeros. */
export function inputValue(v) {
  if (!isNum(v)) return "";
  return String(Number(v.toPrecision(6)));
}

// ---------- units from key suffixes (heel_deg, tpc_t_per_cm, area_0_30_m_rad, …) ----------

const UNIT_TOKENS = new Set(["m", "m2", "m3", "mm", "cm", "kg", "t", "deg", "rad", "s", "kn", "n", "w", "kw", "pa", "per", "hz"]);
const UNIT_PRETTY = { m2: "m²", m3: "m³", n: "N", w: "W", kw: "kW", pa: "Pa", hz: "Hz" };
const DIMENSIONLESS = new Set(["cb", "cp", "cm", "cwp", "cw", "cvp", "ratio", "fn", "verdict"]);

/** Split "tpc_t_per_cm" -> {base: "tpc", unit: "t/cm"}; "cb" -> {base: "cb", unit: ""}. */
const COMPOUND_UNITS = [["_kg_m3", "kg/m³"], ["_m_s2", "m/s²"], ["_m_s", "m/s"], ["_rad_s", "rad/s"], ["_m2_s", "m²/s"]];

export function splitUnit(key) {
  for (const [suffix, unit] of COMPOUND_UNITS) {
    if (String(key).endsWith(suffix) && String(key).length > suffix.length) return { base: String(key).slice(0, -suffix.length), unit };
  }
  const parts = String(key).split("_");
  const unit = [];
  while (parts.length > 1 && UNIT_TOKENS.has(parts[parts.length - 1].toLowerCase())) {
    unit.unshift(parts.pop().toLowerCase());
  }
  // "per" must sit between two units; anything else means we over-consumed.
  while (unit.length && (unit[0] === "per" || unit[unit.length - 1] === "per")) {
    if (unit[0] === "per") parts.push(unit.shift());
    else return { base: key, unit: "" };
  }
  if (!unit.length) return { base: key, unit: "" };
  let s = "";
  let sep = "";
  for (const u of unit) {
    if (u === "per") {
      sep = "/";
      continue;
    }
    s += sep + (UNIT_PRETTY[u] || u);
    sep = "·";
  }
  return { base: parts.join("_"), unit: s };
}

export function unitOf(key) {
  return splitUnit(key).unit;
}

export function isDimensionless(key) {
  return DIMENSIONLESS.has(String(key).toLowerCase());
}

// Readable names for the keys the API returns; unknown keys fall back to the key itself.
const LABELS = {
  draft_m: ["T", "Draft (mean, at amidships)"],
  draft_aft_m: ["T aft", "Draft at the aft end"],
  draft_fwd_m: ["T fwd", "Draft at the forward end"],
  trim_deg: ["Trim", "Trim angle, bow up positive"],
  heel_deg: ["Heel", "Heel angle, starboard down positive"],
  volume_m3: ["∇ volume", "Displaced volume"],
  displacement_kg: ["Δ displacement", "Displacement (mass)"],
  displacement_t: ["Δ displacement", "Displacement (mass)"],
  lcb_m: ["LCB", "Longitudinal centre of buoyancy, from the aft end"],
  tcb_m: ["TCB", "Transverse centre of buoyancy, port positive"],
  vcb_m: ["VCB", "Vertical centre of buoyancy"],
  kb_m: ["KB", "Centre of buoyancy above the baseline"],
  waterplane_area_m2: ["Aw", "Waterplane area"],
  lcf_m: ["LCF", "Longitudinal centre of flotation, from the aft end"],
  bmt_m: ["BMT", "Transverse metacentric radius"],
  bml_m: ["BML", "Longitudinal metacentric radius"],
  kmt_m: ["KMT", "Transverse metacentre above the baseline"],
  kml_m: ["KML", "Longitudinal metacentre above the baseline"],
  gmt_m: ["GMT", "Transverse metacentric height (needs KG)"],
  gml_m: ["GML", "Longitudinal metacentric height (needs KG)"],
  tpc_t_per_cm: ["TPC", "Tonnes per centimetre immersion"],
  mct_t_m_per_cm: ["MCT 1 cm", "Moment to change trim one centimetre"],
  lwl_m: ["LWL", "Waterline length"],
  bwl_m: ["BWL", "Waterline breadth"],
  midship_area_m2: ["AM", "Midship section area"],
  am_m2: ["AM", "Midship section area"],
  cb: ["CB", "Block coefficient"],
  cp: ["CP", "Prismatic coefficient"],
  cm: ["CM", "Midship section coefficient"],
  cwp: ["CWP", "Waterplane coefficient"],
  wetted_surface_m2: ["S wetted", "Wetted surface area"],
  rho_kg_m3: ["ρ water", "Water density"],
  KG_m: ["KG", "Centre of gravity above the baseline"],
  LCG_m: ["LCG", "Longitudinal centre of gravity, from the aft end"],
  TCG_m: ["TCG", "Transverse centre of gravity, port positive"],
  GM_m: ["GM", "Metacentric height"],
  gm_m: ["GM used", "GM used by the criteria"],
  gm_initial_slope_m: ["GM (slope)", "GM from the initial slope of the GZ curve"],
  gm_fit_window_deg: ["GM fit window", "Heel range used for the initial slope"],
  gz_max_m: ["GZmax", "Maximum righting lever"],
  angle_gz_max_deg: ["φ GZmax", "Angle of maximum GZ"],
  gz_at_30_m: ["GZ at 30°", "Righting lever at 30° heel"],
  gz_max_beyond_30_m: ["GZmax ≥ 30°", "Largest GZ at or beyond 30°"],
  angle_gz_max_beyond_30_deg: ["φ GZmax ≥ 30°", "Angle of the largest GZ at or beyond 30°"],
  angle_vanishing_deg: ["φv vanishing", "Angle of vanishing stability"],
  angle_loll_deg: ["φ loll", "Angle of loll"],
  flooding_angle_deg: ["φf flooding", "Downflooding angle"],
  deck_edge_angle_deg: ["φ deck edge", "Deck-edge immersion angle"],
  angle_limit_40_deg: ["Area limit", "Upper limit of the 0–40° areas (40° or φf)"],
  range_positive_deg: ["Range", "Range of positive stability"],
  length_m: ["L", "Length"],
  breadth_m: ["B", "Breadth"],
  depth_m: ["D", "Depth"],
  n_stations: ["Stations", "Number of stations"],
  n_points: ["Heel points", "Number of heel angles computed"],
  heel_min_deg: ["Heel from", "First heel angle"],
  heel_max_deg: ["Heel to", "Last heel angle"],
  area_0_vanishing_upper_deg: ["Area 0–φv upper end", "Upper end of the area to vanishing (φv or the last heel)"],
  volume_rel_error: ["Volume error", "Relative displacement error of the heeled equilibrium"],
};

export function labelOf(key) {
  if (LABELS[key]) return LABELS[key][0];
  const { base } = splitUnit(key);
  const area = /^area_(\d+)_(\d+|gz_max|vanishing)$/.exec(base);
  if (area) {
    const hi = { gz_max: "φ(GZmax)", vanishing: "φv" }[area[2]] || `${area[2]}°`;
    return `Area ${area[1]}°–${hi}`;
  }
  return base.replace(/_/g, " ");
}

export function describe(key) {
  if (LABELS[key]) return LABELS[key][1];
  if (/^area_/.test(key)) return "Area under the GZ curve between the angles named";
  return null;
}

/** Value as shown in tables; kg above 10 t are also given in tonnes. */
export function fmtWithUnit(key, v) {
  const u = unitOf(key);
  const s = /^n_/.test(key) && Number.isInteger(v) ? String(v) : fmt(v);
  if (s === DASH) return { value: s, unit: u || (isDimensionless(key) ? "–" : "") };
  return { value: s, unit: u || (isDimensionless(key) ? "–" : "") };
}

/** A key/value/unit table for a flat dict of numbers. Nested objects are skipped. */
export function kvTable(obj, { order = [], skip = [], caption, id, cls = "kv", showKeys = true } = {}) {
  const keys = Object.keys(obj || {});
  const ordered = [...order.filter((k) => keys.includes(k)), ...keys.filter((k) => !order.includes(k))];
  const rows = [];
  for (const k of ordered) {
    if (skip.includes(k)) continue;
    const v = obj[k];
    if (v !== null && typeof v === "object") continue;
    const { value, unit } = fmtWithUnit(k, v);
    rows.push(
      h("tr", { "data-key": k },
        h("th", { scope: "row", title: `${describe(k) || labelOf(k)} (${k})` }, labelOf(k), showKeys ? h("code", { class: "key" }, k) : null),
        h("td", { class: "num" }, value),
        h("td", { class: "unit" }, unit)),
    );
    if (k.endsWith("_kg") && isNum(v) && Math.abs(v) >= 1e4) {
      rows[rows.length - 1].querySelector("td.num").append(h("span", { class: "alt" }, ` (${fmt(v / 1000)} t)`));
    }
  }
  return h("table", { class: cls, id },
    caption ? h("caption", {}, caption) : null,
    h("thead", {}, h("tr", {}, h("th", { scope: "col" }, "Quantity"), h("th", { scope: "col", class: "num" }, "Value"), h("th", { scope: "col" }, "Unit"))),
    h("tbody", {}, rows));
}

// ---------- form errors next to fields ----------

/** Remove every error message (and marking) from a form. */
export function clearErrors(form) {
  form.querySelectorAll(".field-error").forEach((e) => e.remove());
  form.querySelectorAll("[aria-invalid]").forEach((e) => e.removeAttribute("aria-invalid"));
  form.querySelectorAll(".form-error").forEach((e) => {
    e.textContent = "";
    e.hidden = true;
  });
}

/**
 * Put an ApiError (or Error) next to the input whose data-field matches the server's location.
 * An element matches when its data-field equals the error field, or is its longest prefix
 * (so "params.wave" catches "params.wave.length_m" if there is no finer input). Errors that
 * name no known field go to the form-level `.form-error` box.
 * `resolve(field, err)` may return an element explicitly (view-specific mapping).
 */
export function showErrors(form, err, resolve) {
  clearErrors(form);
  const items = err && err.fieldErrors && err.fieldErrors.length
    ? err.fieldErrors.map((fe) => ({ field: fe.field, msg: fe.msg }))
    : [{ field: err && err.field, msg: null }];
  const detail = (err && (err.detail || err.message)) || "Request failed";
  const fieldEls = [...form.querySelectorAll("[data-field]")];
  let placed = 0;
  const leftovers = [];
  const seen = new Set();
  for (const it of items) {
    let target = resolve ? resolve(it.field, err) : null;
    if (!target && it.field) {
      let best = null;
      for (const el of fieldEls) {
        const f = el.dataset.field;
        for (const alias of f.split("|")) {
          if (it.field === alias || it.field.startsWith(alias + ".")) {
            if (!best || alias.length > best.len) best = { el, len: alias.length };
          }
        }
      }
      target = best && best.el;
    }
    // With several server errors, the message of each one; with one, the full detail.
    const text = items.length > 1 && it.msg ? `${it.field}: ${it.msg}` : detail;
    if (target) {
      if (seen.has(target)) continue;
      seen.add(target);
      markField(target, text);
      placed++;
    } else {
      leftovers.push(text);
    }
  }
  if (!placed || leftovers.length) {
    const box = form.querySelector(".form-error");
    const msg = leftovers.length ? [...new Set(leftovers)].join("; ") : detail;
    if (box) {
      box.textContent = msg;
      box.hidden = false;
    }
  }
}

/** Mark one input (or wrapper with data-field) as invalid and add a message below it. */
export function markField(target, text) {
  const wrap = target.closest(".field") || target;
  const input = target.matches("input,select,textarea") ? target : target.querySelector("input,select,textarea");
  if (input) input.setAttribute("aria-invalid", "true");
  const msg = h("div", { class: "field-error", role: "alert" }, text);
  wrap.append(msg);
  return msg;
}

/** Show a plain message for an error that did not come from a field. */
export function formMessage(form, text) {
  const box = form.querySelector(".form-error");
  if (box) {
    box.textContent = text;
    box.hidden = !text;
  }
}

/** <div class="field" data-field=…><label>Label <span class=unit>[m]</span></label><input …></div> */
export function field({ label, unit, name, field: dataField, type = "number", value, step = "any", min, max, placeholder, title, hint, inputAttrs = {}, id }) {
  const inputId = id || `f-${name}-${Math.random().toString(36).slice(2, 7)}`;
  const input = h("input", {
    id: inputId, name, type, step: type === "number" ? step : null,
    min, max, placeholder, title,
    value: value === undefined || value === null ? null : value,
    inputmode: type === "number" ? "decimal" : null,
    ...inputAttrs,
  });
  return h("div", { class: "field", "data-field": dataField || name },
    h("label", { for: inputId }, label, unit ? h("span", { class: "unit" }, ` [${unit}]`) : null),
    input,
    hint ? h("div", { class: "hint" }, hint) : null);
}

export function selectField({ label, name, options, value, field: dataField, id, hint }) {
  const inputId = id || `f-${name}-${Math.random().toString(36).slice(2, 7)}`;
  const sel = h("select", { id: inputId, name },
    options.map(([v, text]) => h("option", { value: v, selected: v === value }, text)));
  return h("div", { class: "field", "data-field": dataField || name },
    h("label", { for: inputId }, label), sel, hint ? h("div", { class: "hint" }, hint) : null);
}

/** Number from an input; "" -> null, NaN -> NaN (caller decides). */
export function numVal(input) {
  const s = String(input.value ?? "").trim();
  if (s === "") return null;
  return Number(s.replace(",", "."));
}

export function sourceLabel(src) {
  if (src === null || src === undefined) return DASH;
  if (typeof src === "string") return src;
  if (typeof src === "object") {
    const kind = src.kind || src.type || src.format || "";
    const what = src.generator || src.filename || src.name || "";
    return [kind, what].filter(Boolean).join(": ") || JSON.stringify(src);
  }
  return String(src);
}

// ---------- hull summary helpers ----------

function firstNum(...vals) {
  for (const v of vals) if (isNum(v)) return v;
  return null;
}

export function particulars(hull) {
  const p = (hull && hull.particulars) || {};
  const md = (hull && hull.metadata) || {};
  return {
    L: firstNum(p.length_m, p.lpp_m, p.L_m, md.length_m, md.lpp_m),
    B: firstNum(p.breadth_m, p.beam_m, p.B_m, md.breadth_m, md.beam_m),
    D: firstNum(p.depth_m, p.D_m, md.depth_m),
    n: firstNum(p.n_stations, md.n_stations, hull && hull.sections ? hull.sections.length : null),
    T: designDraft(hull),
  };
}

/** The hull's design draft: particulars, then metadata, else null. */
export function designDraft(hull) {
  const p = (hull && hull.particulars) || {};
  const md = (hull && hull.metadata) || {};
  const gp = (md.parameters && typeof md.parameters === "object") ? md.parameters : {};
  return firstNum(p.draft_m, p.design_draft_m, md.draft_m, md.design_draft_m, md.T_m, gp.draft_m, gp.T_m, gp.design_draft_m);
}

/** A KG suggestion from the hull's metadata (loading condition), else null. */
export function metadataKG(hull) {
  const md = (hull && hull.metadata) || {};
  const gp = (md.parameters && typeof md.parameters === "object") ? md.parameters : {};
  const ld = (md.loading && typeof md.loading === "object") ? md.loading : {};
  return firstNum(md.KG_m, md.kg_m, ld.KG_m, gp.KG_m);
}

/** Text made safe for HTML that a library (Plotly) renders as markup: & < > " escaped. */
export function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
}

/** "0, 0.2 0.3" -> {list} or {err}. */
export function parseList(text, what) {
  const toks = String(text || "").split(/[\s,;]+/).filter(Boolean);
  const list = [];
  for (const t of toks) {
    const v = Number(t);
    if (!Number.isFinite(v)) return { err: `${what}: not a number: '${t}'` };
    list.push(v);
  }
  return { list };
}

/** The input (or select) of a field built by :func:`field` / :func:`selectField`. */
export const inp = (f) => f.querySelector("input,select");

/** A value rounded to three significant digits (for defaults shown in a form). */
export const r3 = (v) => Number(v.toPrecision(3));

// ---------- cards and form pieces the views share ----------

/**
 * The error reporting of a form that checks its fields itself: ``bad(field, msg)`` shows ``msg`` at
 * the field (its first data-field location) and returns null; ``num(field, label)`` reads a number
 * as {v} (null when empty) or {err}. ``reveal()`` runs after each error, to bring it into view.
 */
export function fieldErrors(form, reveal) {
  const bad = (f, msg) => {
    showErrors(form, { field: f.dataset.field.split("|")[0], detail: msg });
    reveal();
    return null;
  };
  const num = (f, label) => {
    const v = numVal(inp(f));
    if (Number.isNaN(v)) return { err: bad(f, `${label}: not a number: '${inp(f).value}'`) };
    return { v };
  };
  return { bad, num };
}

/** A form's busy(b) for the job runner: the submit button is disabled and says so while a job runs. */
export function busyOf(btn, idle = btn.textContent) {
  return (b) => {
    btn.disabled = b;
    btn.textContent = b ? "Computing…" : idle;
  };
}

/** The card a form sits in: its title and what it computes above it. */
export function formCard(title, sub, body, { cls = "", ...attrs } = {}) {
  return h("section", { class: cls ? `card form-card ${cls}` : "card form-card", ...attrs },
    h("div", { class: "card-head" }, h("div", {}, h("h3", {}, title), sub ? h("div", { class: "sub" }, sub) : null)),
    body);
}

/** What a result area shows before there is a result. */
export function placeholderCard(title, text, id = null) {
  return h("section", { class: "card placeholder-card", id }, h("h3", {}, title), h("p", { class: "muted" }, text));
}

/** A card of warnings (<li> items): the first ``shown`` listed, the rest folded under "N more". */
export function warningItemsCard(id, items, { label = "Warnings", sub = null, shown = 8 } = {}) {
  return h("section", { class: "card warnings-card", id },
    h("h3", {}, `${label} (${items.length})`),
    sub ? h("div", { class: "sub" }, sub) : null,
    h("ul", { class: "warnings" }, items.slice(0, shown)),
    items.length > shown ? h("details", { class: "more" }, h("summary", {}, `${items.length - shown} more`), h("ul", { class: "warnings" }, items.slice(shown))) : null);
}

/**
 * Add ``row`` (element ``el``) to the end of ``rows`` and of ``parent``; its ✕ button ``del`` takes
 * it out again. ``reindex()`` runs after either, so the rows' error locations follow the list order.
 */
export function addRemovableRow(rows, row, { el, parent, del, reindex }) {
  del.addEventListener("click", () => {
    rows.splice(rows.indexOf(row), 1);
    el.remove();
    reindex();
  });
  rows.push(row);
  parent.append(el);
  reindex();
  return row;
}

/** A delete button that asks twice: the first click arms it ("Confirm delete" for 4 s), the
 *  second runs `onConfirm` (disabled while it runs; `onConfirm` re-enables it on failure). */
export function confirmDelete(button, onConfirm) {
  button.addEventListener("click", async () => {
    if (button.dataset.armed !== "1") {
      button.dataset.armed = "1";
      button.textContent = "Confirm delete";
      button.classList.add("armed");
      setTimeout(() => {
        if (button.isConnected && button.dataset.armed === "1") {
          button.dataset.armed = "0";
          button.textContent = "Delete";
          button.classList.remove("armed");
        }
      }, 4000);
      return;
    }
    button.disabled = true;
    await onConfirm();
  });
  return button;
}

/** Call `refresh` again in 1.5 s while `busy` (something listed is still computing). */
export function refreshWhile(state, busy, refresh) {
  if (!busy) return;
  const t = setTimeout(() => {
    state.timers.delete(t);
    if (state.alive) refresh();
  }, 1500);
  state.timers.add(t);
}

// The resistance form: the craft from the hull or Savitsky's inputs, speeds, options, cases.

import { h, fmt, field, selectField, clearErrors, numVal, particulars, metadataKG, inputValue, isNum, busyOf, addRemovableRow, fieldErrors } from "../../core/ui.js";
import { sectionsOf, displacementUnit, presetsOf } from "../../core/hull.js";
import { fnToMps, mpsToFn, KNOT } from "../../core/units.js";
import { loadingCard } from "../../forms/loading.js";
import { schemaField, readSchemaFields, fillSchemaFields } from "../../forms/schema.js";
import { MAX_SPEEDS, CASE_COLORS, SPEED_UNITS, uid, inp, num } from "./common.js";

/** The preset to start with: the first that has a KG, else the first. */
function defaultPreset(presets) {
  const i = presets.findIndex((c) => isNum(c.KG_m));
  return presets.length ? (i >= 0 ? i : 0) : -1;
}

function hullLength(hull) {
  const p = particulars(hull);
  if (isNum(p.L)) return p.L;
  const xs = sectionsOf(hull).map((s) => s.x);
  return xs.length ? Math.max(...xs) - Math.min(...xs) : null;
}

/** The form; ``schema`` is the resistance kind's params JSON Schema (GET /api/v1/kinds). */
export function buildForm(hull, library, schema) {
  const p = particulars(hull);
  const L = hullLength(hull);
  const { unit: dispUnit, scale: dispScale } = displacementUnit(L);
  const md = hull.metadata || {};
  const gp = md.parameters && typeof md.parameters === "object" ? md.parameters : {};
  const presets = presetsOf(hull);
  const KG0 = metadataKG(hull);
  const kgExample = isNum(p.D) ? `e.g. ${fmt(p.D * 0.5, { sig: 2 })}` : "";

  // --- craft: from the hull, or Savitsky's inputs directly
  const craftName = `res-craft-${uid()}`;
  const modeHull = h("input", { type: "radio", name: craftName, value: "hull", id: "res-mode-hull", checked: true });
  const modeDirect = h("input", { type: "radio", name: craftName, value: "direct", id: "res-mode-direct" });

  const card = loadingCard({
    prefix: "res", hull, geo: { ...p, L }, paths: ["params.loading", "params.cases.0.loading"], waterField: "params.water",
    waterInLoading: true, kgValue: KG0, kgPlaceholder: kgExample, kgHint: "Required: centre of gravity above the baseline (Savitsky’s VCG).",
    lcgPlaceholder: "at-rest LCB", lcgHint: "From the hull origin, forward +; blank: G above the at-rest LCB.",
  });
  const hullBox = h("div", { class: "stack tight", id: "res-hull-inputs", "data-field": "params.hull_id|params.cases.0.hull_id|params.loading|params.cases.0.loading" },
    card.el);

  // Direct inputs, prefilled from what the hull tells (generator parameters, design loading).
  // All but the displacement (shown in t or kg by the hull's size) are built from the kind's
  // params schema; without a hull the contract requires LCG, VCG, beam and deadrise by a rule of
  // its own. The values shown are the hull's, filled after building (the contract has none).
  const xs = sectionsOf(hull).map((s) => s.x);
  const xTransom = xs.length ? Math.min(...xs) : null;
  const hs = hull.hydrostatics && typeof hull.hydrostatics === "object" ? hull.hydrostatics : {};
  const pre0 = presets[defaultPreset(presets)] || {};
  const dDisp0 = isNum(pre0.displacement_kg) ? pre0.displacement_kg : isNum(hs.displacement_kg) ? hs.displacement_kg : null;
  const dispD = field({ label: "Displacement Δ", unit: dispUnit, name: "displacement_kg", id: "res-d-disp", field: "params.displacement_kg|params.cases.0.displacement_kg", min: 0, value: isNum(dDisp0) ? inputValue(dDisp0 / dispScale) : "" });
  const craftField = (name, o) => schemaField(schema, name, { field: `params.${name}|params.cases.0.${name}`, ...o });
  const lcgD = craftField("lcg_m", { id: "res-d-lcg", label: "LCG from the transom", required: true, hint: "Forward of the transom, along the keel." });
  const vcgD = craftField("vcg_m", { id: "res-d-vcg", label: "VCG above the keel", required: true, placeholder: kgExample });
  const beamD = craftField("chine_beam_m", { id: "res-d-beam", label: "Chine beam b", required: true });
  const betaD = craftField("deadrise_deg", { id: "res-d-deadrise", label: "Deadrise β", required: true, hint: "At the LCG; Savitsky’s data: 0–30°." });
  const lenD = craftField("length_m", { id: "res-d-length", label: "Waterline length L", hint: "For Froude numbers (needed with Fn speeds)." });
  const craftFields = [lcgD, vcgD, beamD, betaD, lenD];
  fillSchemaFields({ lcg_m: isNum(hs.lcb_m) && isNum(xTransom) ? hs.lcb_m - xTransom : null, vcg_m: KG0, chine_beam_m: gp.chine_beam_m,
    deadrise_deg: gp.deadrise_deg, length_m: hs.lwl_m ?? L }, craftFields);
  const directBox = h("div", { class: "stack tight", id: "res-direct-inputs" },
    h("div", { class: "row" }, dispD, lcgD),
    h("div", { class: "row" }, vcgD, beamD),
    h("div", { class: "row" }, betaD, lenD),
    h("div", { class: "row", id: "res-direct-water-slot" }));
  const waterF = card.field("water");
  const waterHome = waterF.parentElement; // the loading card's row

  const craftSet = h("fieldset", { class: "sub-fieldset" },
    h("legend", {}, "Craft"),
    h("div", { class: "seg", role: "radiogroup", "aria-label": "Craft given by" },
      h("label", {}, modeHull, " this hull + loading"), h("label", {}, modeDirect, " Savitsky’s inputs")),
    hullBox, directBox);

  // --- speeds
  const unitF = selectField({ label: "Speeds in", name: "speed_unit", id: "res-speed-unit", options: [["fr", "Froude number Fn"], ["kn", "knots"], ["mps", "m/s"]], value: "fr" });
  const fromF = field({ label: "from", name: "v_from", id: "res-v-from", value: "0.5", min: 0 });
  const toF = field({ label: "to", name: "v_to", id: "res-v-to", value: "2", min: 0 });
  const stepF = field({ label: "step", name: "v_step", id: "res-v-step", value: "0.1", min: 0 });
  const speedHint = h("div", { class: "hint", id: "res-speed-hint" });
  const speedGroup = h("div", { class: "field group", id: "res-speeds", "data-field": "params.speeds_mps|params.speeds_kn|params.froude_numbers" },
    h("div", { class: "row three" }, fromF, toF, stepF), speedHint);
  const speedSet = h("fieldset", { class: "sub-fieldset" },
    h("legend", {}, "Speeds"),
    h("div", { class: "row" }, unitF), speedGroup);

  // --- propulsion and options, built from the kind's params schema; not the appendages (a list
  // in the contract, one total drag area in the form)
  const epsF = schemaField(schema, "thrust_angle_deg", { id: "res-thrust-angle", label: "Thrust angle ε", hint: "To the keel, bow up +." });
  const fF = schemaField(schema, "thrust_offset_m", { id: "res-thrust-offset", label: "Thrust offset f", hint: "Thrust line below G." });
  const effF = schemaField(schema, "efficiency", { id: "res-eff", label: "Propulsive efficiency η", hint: "P_D = P_E / η." });
  const dcfF = schemaField(schema, "roughness_allowance", { id: "res-dcf", label: "Roughness allowance ΔCF", hint: "Added to the friction line." });
  const frictionF = schemaField(schema, "friction_line", { id: "res-friction", label: "Friction line", choices: { ittc1957: "ITTC-1957", schoenherr: "Schoenherr (ATTC)" } });
  const sprayF = schemaField(schema, "whisker_spray", { id: "res-spray", label: "Whisker-spray drag", hint: "Savitsky, DeLorme & Datla (2007)." });
  const areaF = schemaField(schema, "frontal_area_m2", { id: "res-frontal", label: "Frontal area (air)", placeholder: "0: no air drag" });
  const cdF = schemaField(schema, "air_drag_coefficient", { id: "res-cd-air", label: "Air drag coefficient", placeholder: "0.7" });
  const optFields = [epsF, fF, effF, dcfF, frictionF, sprayF, areaF, cdF];
  // A blank thrust line is the contract's default (along the keel through G): shown as 0.
  const withThrust = (p) => ({ ...p, thrust_angle_deg: p.thrust_angle_deg ?? 0, thrust_offset_m: p.thrust_offset_m ?? 0 });
  fillSchemaFields(withThrust({}), [epsF, fF]);
  const appF = field({ label: "Appendage drag area C_D·A", unit: "m²", name: "appendage_area", id: "res-app-area", field: "params.appendages", min: 0, placeholder: "0: none", hint: "Drag ½ρV²·C_D·A (shafts, rudders, struts)." });
  const dragMore = h("details", { class: "more", id: "res-more-drag" }, h("summary", {}, "Air and appendage drag"),
    h("div", { class: "row" }, areaF, cdF), h("div", { class: "row" }, appF));
  const optSet = h("fieldset", { class: "sub-fieldset" },
    h("legend", {}, "Propulsion and options"),
    h("div", { class: "row" }, epsF, fF),
    h("div", { class: "row" }, effF, dcfF),
    h("div", { class: "row" }, frictionF, sprayF),
    dragMore);

  // --- compare with other hulls (each its own loading) -> cases
  const others = library.filter((x) => x && x.id !== undefined);
  const cmpSelect = h("select", { id: "res-cmp-select", "aria-label": "Hull to compare" },
    h("option", { value: "" }, "— choose a library hull —"),
    others.map((x) => h("option", { value: String(x.id) }, `${x.name || x.id}${x.id === hull.id ? " (this hull, another loading)" : ""}`)));
  const cmpAdd = h("button", { type: "button", class: "btn small", id: "res-cmp-add", disabled: true }, "+ Add");
  const cmpRows = h("div", { class: "cmp-rows", id: "res-cmp-rows" });
  const cmpSet = h("fieldset", { class: "sub-fieldset", id: "res-compare" },
    h("legend", {}, "Compare with other hulls"),
    h("div", { class: "cmp-add" }, cmpSelect, cmpAdd),
    h("div", { class: "hint" }, "Each hull is solved at the same speeds (the same Froude numbers on its own length) with its own loading; thrust and options are shared."),
    cmpRows);
  const rows = [];
  cmpSelect.addEventListener("change", () => (cmpAdd.disabled = !cmpSelect.value));
  cmpAdd.addEventListener("click", () => {
    const other = others.find((x) => String(x.id) === cmpSelect.value);
    if (!other) return;
    addRow(other);
    cmpSelect.value = "";
    cmpAdd.disabled = true;
  });

  function addRow(other, loading) {
    const Lo = hullLength(other);
    const du = displacementUnit(Lo);
    const pr = presetsOf(other);
    const c = loading || pr[defaultPreset(pr)] || {};
    const useDisp = isNum(c.displacement_kg) && !isNum(c.draft_m);
    const modeSel = h("select", { class: "cmp-mode", "aria-label": "Loading given by" },
      h("option", { value: "draft", selected: !useDisp }, "Draft T [m]"),
      h("option", { value: "displacement", selected: useDisp }, `Displ. Δ [${du.unit}]`));
    const valIn = h("input", { type: "number", step: "any", min: 0, class: "cmp-value", "aria-label": "Draft or displacement",
      value: useDisp ? inputValue(c.displacement_kg / du.scale) : inputValue(isNum(c.draft_m) ? c.draft_m : particulars(other).T) });
    const kgIn = h("input", { type: "number", step: "any", class: "cmp-kg", "aria-label": "KG [m]", value: inputValue(c.KG_m ?? metadataKG(other)), placeholder: "KG" });
    const lcgIn = h("input", { type: "number", step: "any", class: "cmp-lcg", "aria-label": "LCG [m]", value: inputValue(c.LCG_m), placeholder: "LCB" });
    const del = h("button", { type: "button", class: "btn small ghost cmp-del", title: "Remove this hull from the comparison" }, "✕");
    const valF = h("div", { class: "field" }, h("label", {}, modeSel), valIn);
    const kgF_ = h("div", { class: "field" }, h("label", {}, "KG ", h("span", { class: "unit" }, "[m]")), kgIn);
    const lcgF_ = h("div", { class: "field" }, h("label", {}, "LCG ", h("span", { class: "unit" }, "[m]")), lcgIn);
    const title = h("div", { class: "cmp-title" }, h("span", { class: "swatch" }), h("strong", {}, other.name || other.id), del);
    const el = h("div", { class: "cmp-row", "data-hull-id": String(other.id) }, title, h("div", { class: "row three" }, valF, kgF_, lcgF_));
    const row = { el, hull: other, scale: du.scale, modeSel, valIn, kgIn, lcgIn, valF, kgF: kgF_, lcgF: lcgF_ };
    return addRemovableRow(rows, row, { el, parent: cmpRows, del, reindex });
  }
  // Error locations of the compared hulls: params.cases.{k}.… with k = 1, 2, … in list order.
  function reindex() {
    rows.forEach((r, i) => {
      const k = i + 1;
      r.el.dataset.field = `params.cases.${k}`;
      r.valF.dataset.field = `params.cases.${k}.loading.draft_m|params.cases.${k}.loading.displacement_kg|params.cases.${k}.loading`;
      r.kgF.dataset.field = `params.cases.${k}.loading.KG_m`;
      r.lcgF.dataset.field = `params.cases.${k}.loading.LCG_m`;
      r.el.querySelector(".swatch").style.background = CASE_COLORS[k % CASE_COLORS.length];
    });
    cmpSet.classList.toggle("has-rows", rows.length > 0);
  }

  const submitBtn = h("button", { type: "submit", class: "btn primary", id: "res-submit" }, "Compute resistance");
  const el = h("form", { id: "res-form", class: "form compact", novalidate: true },
    craftSet, speedSet, optSet, cmpSet,
    h("div", { class: "form-error", role: "alert", hidden: true }),
    h("div", { class: "actions" }, submitBtn));

  const syncMode = () => {
    const direct = modeDirect.checked;
    hullBox.hidden = direct;
    directBox.hidden = !direct;
    // One water for the whole sweep: in the loading card (hull) or under the direct inputs.
    (direct ? directBox.querySelector("#res-direct-water-slot") : waterHome).append(waterF);
    updateHint();
  };
  [modeHull, modeDirect].forEach((r) => r.addEventListener("change", syncMode));
  card.onChange(() => updateHint());

  // Speeds: the list, and a hint with its range in the other units.
  function speedList() {
    const a = numVal(inp(fromF));
    const b = numVal(inp(toF));
    const s = numVal(inp(stepF));
    const u = SPEED_UNITS[inp(unitF).value].label;
    if (![a, b].every(isNum)) return { err: "Speeds: ‘from’ and ‘to’ must be numbers" };
    if (!(a > 0)) return { err: `Speeds must be greater than 0: ‘from’ is ${inputValue(a)} ${u}` };
    if (b < a) return { err: "Speeds: ‘to’ must not be less than ‘from’" };
    if (b === a) return { list: [a] };
    if (!isNum(s)) return { err: "Speeds: the step must be a number" };
    if (!(s > 0)) return { err: "Speeds: the step must be greater than 0" };
    const n = Math.floor((b - a) / s + 1e-9) + 1;
    if (n > MAX_SPEEDS) return { err: `Speeds: the range gives ${n} speeds; use at most ${MAX_SPEEDS} (a larger step)` };
    const list = Array.from({ length: n }, (_, i) => Number((a + i * s).toPrecision(10)));
    if (list[list.length - 1] < b - 1e-9 * Math.max(1, b)) list.push(b);
    return { list };
  }
  function currentLength() {
    if (modeDirect.checked) return numVal(inp(lenD));
    return isNum(hs.lwl_m) ? hs.lwl_m : L;
  }
  function updateHint() {
    const r = speedList();
    const unit = inp(unitF).value;
    if (r.err) {
      speedHint.textContent = "";
      return;
    }
    const lst = r.list;
    const Lw = currentLength();
    const lo = lst[0];
    const hi = lst[lst.length - 1];
    const range = (x, y, d) => (x === y ? fmt(x, { sig: d }) : `${fmt(x, { sig: d })}–${fmt(y, { sig: d })}`);
    let other = "";
    const toMps = (v) => (unit === "kn" ? v * KNOT : unit === "mps" ? v : isNum(Lw) && Lw > 0 ? fnToMps(v, Lw) : null);
    const mLo = toMps(lo);
    const mHi = toMps(hi);
    if (isNum(mLo) && isNum(mHi)) {
      const bits = [];
      if (unit !== "kn") bits.push(`${range(mLo / KNOT, mHi / KNOT, 3)} kn`);
      if (unit !== "mps") bits.push(`${range(mLo, mHi, 3)} m/s`);
      if (unit !== "fr" && isNum(Lw) && Lw > 0) bits.push(`Fn ${range(mpsToFn(mLo, Lw), mpsToFn(mHi, Lw), 3)}`);
      other = ` ≈ ${bits.join(", ")}${isNum(Lw) ? ` (L = ${fmt(Lw)} m)` : ""}`;
    } else if (unit === "fr") {
      other = " — give the waterline length for Froude numbers";
    }
    speedHint.textContent = `${lst.length} speed${lst.length === 1 ? "" : "s"}${other}`;
  }
  [fromF, toF, stepF, lenD].forEach((f) => inp(f).addEventListener("input", updateHint));
  // Switching the unit converts the range so that the speeds stay the same.
  let lastUnit = inp(unitF).value;
  inp(unitF).addEventListener("change", () => {
    const u = inp(unitF).value;
    const Lw = currentLength();
    const k = (x) => (x === "kn" ? KNOT : x === "mps" ? 1 : isNum(Lw) && Lw > 0 ? fnToMps(1, Lw) : null);
    const f0 = k(lastUnit);
    const f1 = k(u);
    if (isNum(f0) && isNum(f1)) {
      for (const f of [fromF, toF, stepF]) {
        const v = numVal(inp(f));
        if (isNum(v)) inp(f).value = inputValue(Number(((v * f0) / f1).toPrecision(3)));
      }
    }
    lastUnit = u;
    updateHint();
  });

  syncMode();

  function collect() {
    clearErrors(el);
    const { bad, num } = fieldErrors(el, () => api_.revealErrors());
    const water = inp(waterF).value;
    let craft;
    let label0;
    if (modeHull.checked) {
      const ld = card.read();
      if (!ld) {
        api_.revealErrors();
        return null;
      }
      const { loading } = ld;
      craft = { hull_id: hull.id, loading };
      label0 = hull.name || `hull ${hull.id}`;
    } else {
      craft = {};
      const r = num(dispD, "Displacement");
      if ("err" in r) return null;
      if (r.v !== null) craft.displacement_kg = r.v * dispScale; // missing: the API names it
      label0 = "Savitsky inputs";
    }
    const sp = speedList();
    if (sp.err) return bad(speedGroup, sp.err);
    const body = { [SPEED_UNITS[inp(unitF).value].param]: sp.list, water };
    const ra = num(appF, "Appendage drag area");
    if ("err" in ra) return null;
    if (ra.v !== null && ra.v !== 0) body.appendages = [{ name: "appendages", drag_area_m2: ra.v }];
    // Last, as ``bad`` clears every message: each field the contract refuses is marked at once.
    const craftOk = modeDirect.checked ? readSchemaFields(craft, craftFields) : true;
    if (!(readSchemaFields(body, optFields) && craftOk)) {
      api_.revealErrors();
      return null;
    }

    if (!rows.length) return { kind: "resistance", params: { ...craft, ...body } };
    const used = new Set();
    const unique = (s) => {
      let t = s;
      for (let m = 2; used.has(t); m++) t = `${s} #${m}`;
      used.add(t);
      return t;
    };
    const cases = [{ label: unique(label0), ...craft }];
    for (const r of rows) {
      const loading = { water };
      const v = numVal(r.valIn);
      if (Number.isNaN(v)) return bad(r.valF, `${r.hull.name}: not a number: '${r.valIn.value}'`);
      if (v !== null) loading[r.modeSel.value === "draft" ? "draft_m" : "displacement_kg"] = r.modeSel.value === "draft" ? v : v * r.scale;
      for (const [input, k, f] of [[r.kgIn, "KG_m", r.kgF], [r.lcgIn, "LCG_m", r.lcgF]]) {
        const x = numVal(input);
        if (Number.isNaN(x)) return bad(f, `${r.hull.name}: not a number: '${input.value}'`);
        if (x !== null) loading[k] = x;
      }
      cases.push({ label: unique(r.hull.name || `hull ${r.hull.id}`), hull_id: r.hull.id, loading });
    }
    return { kind: "resistance", params: { ...body, cases } };
  }

  el.addEventListener("submit", (ev) => {
    ev.preventDefault();
    const body = collect();
    if (body && api_.onSubmit) api_.onSubmit(body);
  });

  function fillCraft(c) {
    if (!c) return;
    if (c.hull_id !== null && c.hull_id !== undefined && c.loading) {
      modeHull.checked = true;
      card.fill(c.loading, c.loading.water);
    } else if (isNum(c.displacement_kg)) {
      modeDirect.checked = true;
      inp(dispD).value = inputValue(c.displacement_kg / dispScale);
      fillSchemaFields(c, craftFields);
    }
    syncMode();
  }

  const api_ = {
    el,
    onSubmit: null,
    busy: busyOf(submitBtn),
    /** Open the collapsed "Air and appendage drag" when an error sits inside it. */
    revealErrors() {
      if (dragMore.querySelector(".field-error")) dragMore.open = true;
      const first = el.querySelector(".field-error");
      if (first && first.scrollIntoView) first.scrollIntoView({ block: "nearest" });
    },
    resolver(fieldName) {
      const f = String(fieldName || "");
      if (/^(params\.)?(cases\.0\.)?loading$/.test(f)) return card.field("draft_m");
      if (/^params\.cases\.(\d+)\.loading$/.test(f)) {
        const k = Number(/cases\.(\d+)/.exec(f)[1]);
        return rows[k - 1] ? rows[k - 1].valF : null;
      }
      if (/^params\.(cases\.0\.)?(speeds_mps|speeds_kn|froude_numbers)/.test(f)) return speedGroup;
      if (/^params\.(cases\.0\.)?hull_id/.test(f)) return modeHull.checked ? hullBox : null;
      if (/^params\.appendages/.test(f)) return appF;
      return null;
    },
    /** Fill the form from a job's params (a reload of #/hulls/{id}/resistance/{job}). */
    fill(params) {
      const cases = Array.isArray(params.cases) && params.cases.length ? params.cases : null;
      fillCraft(cases ? cases[0] : params);
      if (params.water) inp(waterF).value = params.water;
      const key = Object.keys(SPEED_UNITS).find((k) => Array.isArray(params[SPEED_UNITS[k].param]));
      if (key) {
        const lst = params[SPEED_UNITS[key].param];
        inp(unitF).value = key;
        lastUnit = key;
        inp(fromF).value = inputValue(lst[0]);
        inp(toF).value = inputValue(lst[lst.length - 1]);
        inp(stepF).value = lst.length > 1 ? inputValue(Number((lst[1] - lst[0]).toPrecision(6))) : inp(stepF).value;
      }
      fillSchemaFields(withThrust(params), optFields);
      const apps = Array.isArray(params.appendages) ? params.appendages : [];
      inp(appF).value = apps.length ? inputValue(apps.reduce((s, a) => s + (a.drag_area_m2 || 0), 0)) : "";
      rows.splice(0).forEach((r) => r.el.remove());
      if (cases) {
        for (const c of cases.slice(1)) {
          const other = others.find((x) => x.id === c.hull_id);
          if (other && c.loading) addRow(other, c.loading);
        }
      }
      reindex();
      updateHint();
    },
    /** Put a result's Savitsky inputs into the direct-input mode. */
    useDirect(c) {
      fillCraft({ ...c, hull_id: null });
      craftSet.scrollIntoView({ block: "start", behavior: "smooth" });
    },
  };
  updateHint();
  return api_;
}

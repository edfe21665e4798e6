// Effects measured apart: when the data cannot tell look-alikes apart (air drag and whisker spray on
// one resistance curve), the diagnosis names those whose size can be measured directly
// (measure_apart). This card takes the measured values and makes a new study of the same data
// with them held (conditions.measured_effects), so the fit is left to the effects that remain.
//
//   GET  /api/v1/effects?kind=…          parameter names, units and bounds; how each is measured
//   GET  /api/v1/studies/{id}            the study's conditions and measured columns (or records)
//   POST /api/v1/studies                 the same hull, kind and data with measured_effects

import { request } from "../../core/api.js";
import { h, field, numVal, clearErrors, markField, showErrors, formMessage } from "../../core/ui.js";
import { toCsv } from "../../core/plots.js";
import { arr } from "./common.js";

const KEY = "measured_effects";

function columnsCsv(columns) {
  const names = Object.keys(columns || {});
  const n = names.length ? arr(columns[names[0]]).length : 0;
  const rows = Array.from({ length: n }, (_, i) => names.map((c) => columns[c][i]));
  return toCsv(names, rows);
}

/** The request for a copy of ``study`` (read with its measurement) holding ``measured``. */
function studyWithMeasured(study, measured) {
  const withKey = (c) => ({ ...(c || {}), [KEY]: { ...((c || {})[KEY] || {}), ...measured } });
  const body = { hull_id: study.hull_id, kind: study.kind, name: `${study.name || `study ${study.id}`} · measured apart` };
  if (arr(study.records).length > 1) {
    body.records = study.records.map((r) => ({ label: r.label, conditions: withKey(r.conditions),
      measurements_csv: columnsCsv(r.measurement) }));
  } else {
    body.conditions = withKey(study.conditions);
    body.measurements_csv = columnsCsv(study.measurement);
  }
  return body;
}

/** The card, or null when the diagnosis names nothing to measure apart. */
export function measureApartCard(r, study) {
  const ids = arr(r.measure_apart);
  if (!ids.length || !study) return null;
  const form = h("form", { class: "st-measure-apart", id: "st-measure-apart", novalidate: true });
  const rows = h("div", { class: "st-measure-rows" });
  const inputs = []; // {effect, name, input, label}
  const submit = h("button", { type: "submit", class: "btn small primary", id: "st-measure-create" },
    "New study with these measured apart");
  form.append(
    h("div", {}, h("strong", {}, "Measure apart to settle it"),
      h("div", { class: "hint" }, "The data give the sum of these look-alikes, not its split. Enter what you measured directly; "
        + "a new study of the same data holds those values (conditions.measured_effects) and fits the rest. Leave an effect "
        + "empty if you did not measure it; enter 0 if you know it is absent.")),
    rows, h("div", { class: "form-error", hidden: true }), submit);

  request("GET", "/effects", { query: { kind: study.kind } }).then((cat) => {
    const byId = new Map(arr(cat && cat.effects).map((e) => [e.id, e]));
    for (const eid of ids) {
      const e = byId.get(eid);
      if (!e) continue;
      const fields = arr(e.parameters).map((p) => {
        const unit = p.unit === "-" ? "" : String(p.unit).replace("^2", "²").replace("^3", "³");
        const f = field({ label: p.name, unit, name: `${eid}.${p.name}`,
          field: `conditions.${KEY}.${eid}.${p.name}`, min: p.lower, max: p.upper,
          placeholder: "not measured", title: p.description, id: `st-ma-${eid.replace(/\W/g, "-")}-${p.name}` });
        inputs.push({ effect: eid, name: p.name, input: f.querySelector("input"), label: `${e.title}: ${p.name}` });
        return f;
      });
      rows.append(h("div", { class: "st-measure-row", "data-effect": eid },
        h("div", {}, h("strong", {}, e.title), h("div", { class: "hint" }, e.measured_by || "")), ...fields));
    }
  }).catch((err) => formMessage(form, `the effect catalog could not be read: ${err.message}`));

  form.addEventListener("submit", async (ev) => {
    ev.preventDefault();
    clearErrors(form);
    const measured = {};
    let ok = true;
    for (const it of inputs) {
      const v = numVal(it.input);
      if (v === null) continue;
      if (!Number.isFinite(v)) {
        markField(it.input, `${it.label}: must be a number`);
        ok = false;
        continue;
      }
      (measured[it.effect] = measured[it.effect] || {})[it.name] = v;
    }
    for (const it of inputs) { // an effect is measured whole or not at all
      if (measured[it.effect] && !(it.name in measured[it.effect])) {
        markField(it.input, `${it.label}: give every parameter of a measured effect`);
        ok = false;
      }
    }
    if (ok && !Object.keys(measured).length) {
      formMessage(form, "Enter at least one measured value.");
      ok = false;
    }
    if (!ok) return;
    submit.disabled = true;
    try {
      const full = await request("GET", `/studies/${encodeURIComponent(study.id)}`);
      const made = await request("POST", "/studies", { json: studyWithMeasured(full, measured) });
      location.hash = `#/studies/${encodeURIComponent(made.id)}`;
    } catch (err) {
      // a record's error (records.N.conditions.measured_effects…) lands on the same input
      showErrors(form, err, (f) => {
        const m = /measured_effects\.(.+)$/.exec(String(f || ""));
        const hit = m && inputs.find((it) => `${it.effect}.${it.name}` === m[1]);
        return hit ? hit.input : null;
      });
    } finally {
      submit.disabled = false;
    }
  });
  return h("div", { class: "notice st-measure-card" }, form);
}

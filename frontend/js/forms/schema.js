// Form fields built from a job kind's params JSON Schema (GET /api/v1/kinds, the pydantic
// contract of the kind): the unit, the bounds, the default, the choices and the meaning of a
// field come from the contract, so a form cannot drift from what the API accepts. The view
// gives what a schema cannot: the label, the element id and the layout.

import { api } from "../core/api.js";
import { h, field, selectField, isNum, inputValue, numVal, markField, unitOf } from "../core/ui.js";

let schemas = null;

/** {kind name: params JSON Schema} of every registered kind, fetched once per page. */
export function kindSchemas() {
  if (!schemas) {
    schemas = api.kinds().then((body) => Object.fromEntries((body.kinds || []).map((k) => [k.name, k.params_schema])));
    schemas.catch(() => { schemas = null; }); // a failed fetch is retried by the next caller
  }
  return schemas;
}

const PRETTY_POWERS = [[/\^2\b/g, "²"], [/\^3\b/g, "³"], [/\^4\b/g, "⁴"]];

/** The property ``name`` of ``schema``: an optional value (anyOf [T, null]) is read as T. */
export function property(schema, name) {
  const p = schema && schema.properties && schema.properties[name];
  if (!p) throw new Error(`'${name}' is not a parameter of this kind`);
  const nullable = Array.isArray(p.anyOf) && p.anyOf.some((s) => s.type === "null");
  const base = nullable ? p.anyOf.find((s) => s.type !== "null") || {} : p;
  const required = (schema.required || []).includes(name);
  // "[m^2]" at the end of the description is the unit; else the name's suffix (_m, _deg, ...)
  const m = /\[([^\]]+)\]\s*$/.exec(p.description || "");
  let unit = m ? m[1] : unitOf(name);
  for (const [re, s] of PRETTY_POWERS) unit = unit.replace(re, s);
  return {
    type: base.type, enum: base.enum, default: p.default ?? null, optional: !required, unit: unit === "-" ? "" : unit,
    description: m ? p.description.slice(0, m.index).trim() : p.description || "",
    lower: base.minimum ?? base.exclusiveMinimum ?? null, lowerOpen: base.exclusiveMinimum !== undefined,
    upper: base.maximum ?? base.exclusiveMaximum ?? null, upperOpen: base.exclusiveMaximum !== undefined,
  };
}

/**
 * One form field for parameter ``name`` of a kind's ``schema`` (a number, a choice or a switch).
 * ``choices`` {value: text} labels the enum values (default: the values themselves). Returns
 * the field's wrapper element; :func:`readSchemaFields` and :func:`fillSchemaFields` read and fill it.
 */
export function schemaField(schema, name, { id, label, hint, placeholder, choices = {} }) {
  const p = property(schema, name);
  const dataField = `params.${name}`;
  let el;
  if (p.type === "boolean") {
    el = h("div", { class: "field check", "data-field": dataField },
      h("label", { class: "rl-check" }, h("input", { type: "checkbox", id, checked: p.default === true }), label),
      hint ? h("div", { class: "hint" }, hint) : null);
  } else if (Array.isArray(p.enum)) {
    el = selectField({ label, name, id, field: dataField, value: p.default,
      options: p.enum.map((v) => [v, choices[v] || String(v)]), hint: hint || p.description || null });
  } else {
    el = field({ label, unit: p.unit, name, id, field: dataField, value: isNum(p.default) ? inputValue(p.default) : null,
      min: p.lower ?? undefined, max: p.upper ?? undefined, step: p.type === "integer" ? 1 : "any",
      placeholder: placeholder || (p.optional && !isNum(p.default) ? "optional" : undefined),
      title: p.description || undefined, hint });
  }
  el.schemaParam = { name, label, p };
  return el;
}

function control(el) {
  return el.querySelector("input,select");
}

/** Why number ``v`` breaks the bounds of ``p`` (null when it keeps them). */
function outOfBounds(v, p) {
  const u = p.unit ? ` ${p.unit}` : "";
  if (p.lower !== null && (v < p.lower || (p.lowerOpen && v === p.lower))) return `must be ${p.lowerOpen ? ">" : "≥"} ${p.lower}${u}`;
  if (p.upper !== null && (v > p.upper || (p.upperOpen && v === p.upper))) return `must be ${p.upperOpen ? "<" : "≤"} ${p.upper}${u}`;
  return null;
}

/** Each field's value into ``params[name]`` (a blank optional number is left out); every broken
 * rule is marked at its field, named by its label. False when any field was refused. */
export function readSchemaFields(params, fields) {
  let ok = true;
  for (const el of fields) {
    const { name, label, p } = el.schemaParam;
    const input = control(el);
    if (p.type === "boolean") {
      params[name] = input.checked;
      continue;
    }
    if (Array.isArray(p.enum)) {
      params[name] = input.value;
      continue;
    }
    const v = numVal(input);
    const why = v === null ? (p.optional ? null : "required")
      : Number.isNaN(v) ? `not a number: '${input.value}'`
        : p.type === "integer" && !Number.isInteger(v) ? "must be a whole number" : outOfBounds(v, p);
    if (why) {
      markField(el, `${label}: ${why}`);
      ok = false;
    } else if (v !== null) params[name] = v;
  }
  return ok;
}

/** Put ``params[name]`` (or the schema's default) into each field: the inverse of readSchemaFields. */
export function fillSchemaFields(params, fields) {
  for (const el of fields) {
    const { name, p } = el.schemaParam;
    const v = params[name] ?? p.default;
    const input = control(el);
    if (p.type === "boolean") input.checked = v === true;
    else if (Array.isArray(p.enum)) { if (v !== null) input.value = v; } else input.value = inputValue(v);
  }
}

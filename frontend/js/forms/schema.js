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

/** ``s`` itself, or the ``$defs`` entry of ``root`` its ``$ref`` ("#/$defs/Name") points at. */
function deref(root, s) {
  if (!s || !s.$ref) return s;
  const m = /^#\/\$defs\/([^/]+)$/.exec(s.$ref);
  const d = m && root.$defs && root.$defs[m[1]];
  if (!d) throw new Error(`unresolved $ref '${s.$ref}'`);
  return d;
}

/** An optional value (anyOf [T, null]) read as T, a $ref resolved. */
function nonNull(root, p) {
  const nullable = Array.isArray(p.anyOf) && p.anyOf.some((s) => s.type === "null");
  return deref(root, nullable ? p.anyOf.find((s) => s.type !== "null") || {} : p);
}

/** [object schema, key] holding ``name``: "wave.height_m" is key "height_m" of the object
 * ``wave`` points at (through ``$defs``/``$ref``, an optional object read as the object). */
function owner(schema, name) {
  const parts = String(name).split(".");
  let obj = schema;
  for (const part of parts.slice(0, -1)) {
    const p = obj && obj.properties && obj.properties[part];
    if (!p) throw new Error(`'${name}' is not a parameter of this kind`);
    obj = nonNull(schema, p);
  }
  return [obj, parts[parts.length - 1]];
}

/** ``obj[a][b]`` for the dotted name "a.b" (undefined where a part is missing). */
function getPath(obj, name) {
  return String(name).split(".").reduce((o, k) => (o === null || o === undefined ? undefined : o[k]), obj);
}

/** ``obj[a][b] = v`` for the dotted name "a.b", making the objects on the way. */
function setPath(obj, name, v) {
  const parts = String(name).split(".");
  let o = obj;
  for (const k of parts.slice(0, -1)) {
    if (o[k] === null || o[k] === undefined || typeof o[k] !== "object") o[k] = {};
    o = o[k];
  }
  o[parts[parts.length - 1]] = v;
}

/** The property ``name`` of ``schema``: an optional value (anyOf [T, null]) is read as T. A
 * dotted name ("wave.height_m") is a property of a nested object, found through ``$defs``. */
export function property(schema, name) {
  const [obj, key] = owner(schema, name);
  const p = obj && obj.properties && obj.properties[key];
  if (!p) throw new Error(`'${name}' is not a parameter of this kind`);
  const base = nonNull(schema, p);
  const required = (obj.required || []).includes(key);
  // "[m^2]" at the end of the description is the unit; else the name's suffix (_m, _deg, ...)
  const m = /\[([^\]]+)\]\s*$/.exec(p.description || "");
  let unit = m ? m[1] : unitOf(key);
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
 * ``choices`` {value: text} labels the enum values (default: the values themselves). A choice's
 * hint defaults to the schema's description (``hint: null``: none). ``required`` makes an optional
 * value required (where the contract requires it by a rule of its own, e.g. a regular wave's height).
 * ``field`` is the wrapper's data-field, the API error locations that land on it (default
 * "params.<name>"; several joined by "|", e.g. "params.lcg_m|params.cases.0.lcg_m").
 * Returns the field's wrapper element; :func:`readSchemaFields` and :func:`fillSchemaFields` read
 * and fill it.
 */
export function schemaField(schema, name, { id, label, hint, placeholder, choices = {}, required = false, field: at = null }) {
  const p = property(schema, name);
  if (required) p.optional = false;
  const dataField = at || `params.${name}`;
  let el;
  if (p.type === "boolean") {
    el = h("div", { class: "field check", "data-field": dataField },
      h("label", { class: "rl-check" }, h("input", { type: "checkbox", id, checked: p.default === true }), label),
      hint ? h("div", { class: "hint" }, hint) : null);
  } else if (Array.isArray(p.enum)) {
    el = selectField({ label, name, id, field: dataField, value: p.default,
      options: p.enum.map((v) => [v, choices[v] || String(v)]), hint: hint === undefined ? p.description || null : hint });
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

/** Each field's value into ``params[name]`` (a dotted name into its nested object, made if need
 * be; a blank optional number is left out); every broken rule is marked at its field, named by
 * its label. False when any field was refused. */
export function readSchemaFields(params, fields) {
  let ok = true;
  for (const el of fields) {
    const { name, label, p } = el.schemaParam;
    const input = control(el);
    if (p.type === "boolean") {
      setPath(params, name, input.checked);
      continue;
    }
    if (Array.isArray(p.enum)) {
      setPath(params, name, input.value);
      continue;
    }
    const v = numVal(input);
    const why = v === null ? (p.optional ? null : "required")
      : Number.isNaN(v) ? `not a number: '${input.value}'`
        : p.type === "integer" && !Number.isInteger(v) ? "must be a whole number" : outOfBounds(v, p);
    if (why) {
      markField(el, `${label}: ${why}`);
      ok = false;
    } else if (v !== null) setPath(params, name, v);
  }
  return ok;
}

/** Put ``params[name]`` (or the schema's default) into each field: the inverse of readSchemaFields. */
export function fillSchemaFields(params, fields) {
  for (const el of fields) {
    const { name, p } = el.schemaParam;
    const v = getPath(params, name) ?? p.default;
    const input = control(el);
    if (p.type === "boolean") input.checked = v === true;
    else if (Array.isArray(p.enum)) { if (v !== null) input.value = v; } else input.value = inputValue(v);
  }
}

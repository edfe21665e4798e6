// One editable deck point (label, x, y, z) of a points table, removable: the MSI form's points in
// hull axes and the comparison form's points at a fraction of each hull's length share it.

import { h, inputValue, addRemovableRow } from "../core/ui.js";

/** A row for `pt` appended to `rows` (see addRemovableRow); `x` {value, label, min, max} says
 *  what x means here, `z` is the default height, `labelMax` the longest label. */
export function deckPointRow(rows, pt, { x, z = 0, labelMax, parent, reindex }) {
  const mk = (type, v, cls, extra) => h("input", { type, step: "any", class: cls, value: v === undefined || v === null ? null : (type === "text" ? v : inputValue(v)), ...extra });
  const labelIn = mk("text", pt.label ?? `point ${rows.length + 1}`, "pt-label", { "aria-label": "Point label", maxlength: labelMax });
  const xIn = mk("number", x.value, "pt-x", { "aria-label": x.label, min: x.min, max: x.max });
  const yIn = mk("number", pt.y_m ?? 0, "pt-y", { "aria-label": "y [m]" });
  const zIn = mk("number", pt.z_m ?? z, "pt-z", { "aria-label": "z [m]" });
  const cells = [labelIn, xIn, yIn, zIn].map((i) => h("div", { class: "field" }, i));
  const del = h("button", { type: "button", class: "btn small ghost pt-del", title: "Remove this point" }, "✕");
  const tr = h("tr", { class: "pt-row" }, cells.map((c, i) => h("td", { class: i ? "num" : null }, c)), h("td", {}, del));
  return addRemovableRow(rows, { tr, labelIn, xIn, yIn, zIn, cells }, { el: tr, parent, del, reindex });
}

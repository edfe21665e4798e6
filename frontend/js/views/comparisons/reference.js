// The published values beside hullab's (a ready-made case, e.g. seed 002): the view's `reference`
// {source, rows [{criterion, paper {hull: value in the row's unit}, published {hull: "5.36 cm"},
// ours {hull: value}, source, difference}], paper_winner, notes}. One row per criterion with,
// per hull, the paper's value over hullab's; the reason they differ on a row of its own below.

import { h, isNum } from "../../core/ui.js";
import { arr, unitText, valueText } from "./common.js";

function pair(r, x, unit) {
  const paper = r.paper[x.key];
  const ours = r.ours[x.key];
  const ratio = isNum(paper) && isNum(ours) && paper !== 0 ? ours / paper : null;
  return h("td", { class: "num cmp-ref-cell", "data-hull": x.key, title: `as printed: ${r.published[x.key] || "—"}` },
    h("div", { class: "cmp-ref-paper" }, valueText(paper, unit)),
    h("div", { class: "cmp-ref-ours" }, valueText(ours, unit), isNum(ratio) ? h("span", { class: "muted" }, ` ×${ratio.toFixed(2)}`) : null));
}

export function referenceCard(view, hulls) {
  const ref = view.reference;
  if (!ref) return null;
  const rows = new Map(arr(view.rows).map((r) => [r.criterion, r]));
  const winner = hulls.find((x) => x.id === ref.paper_winner);
  const bodies = arr(ref.rows).map((r) => {
    const row = rows.get(r.criterion) || {};
    return h("tbody", { class: "cmp-ref-group" },
      h("tr", { "data-criterion": r.criterion },
        h("th", { scope: "row", class: "text" }, row.title || r.criterion, h("div", { class: "muted small" }, r.source)),
        h("td", { class: "text" }, unitText(row.unit)),
        ...hulls.map((x) => pair(r, x, row.unit))),
      h("tr", { class: "cmp-ref-why" }, h("td", { colspan: String(2 + hulls.length), class: "text small muted" }, `Why they differ: ${r.difference}`)));
  });
  return h("section", { class: "card", id: "cmp-reference" },
    h("div", { class: "card-head" }, h("div", {}, h("h3", {}, "Beside the published values"),
      h("div", { class: "sub" }, `${ref.source}. In each cell the paper’s value (top, converted to the row’s unit; hover for it as printed) `
        + "and hullab’s (below, × hullab over the paper)." + (winner ? ` The paper chose ${winner.name}.` : "")))),
    h("div", { class: "table-wrap" },
      h("table", { class: "data cmp-reference-table" },
        h("thead", {}, h("tr", {}, h("th", { class: "text" }, "Criterion"), h("th", { class: "text" }, "Unit"),
          ...hulls.map((x) => h("th", { class: "num" }, x.name)))),
        ...bodies)),
    arr(ref.notes).length ? h("ul", { class: "muted small" }, ref.notes.map((n) => h("li", {}, n))) : null);
}

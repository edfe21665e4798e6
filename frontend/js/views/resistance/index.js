// Resistance view: speed sweep form -> POST /api/v1/jobs {kind:"resistance", params} -> poll
// GET /api/v1/jobs/{id} (progress bar) -> resistance and power, running attitude, resistance
// components and Savitsky's porpoising chart vs speed, with the method's validity warnings per
// speed; CSV from GET /api/v1/jobs/{id}/result.csv. The job id is kept in the URL
// (#/hulls/{id}/resistance/{job_id}) so a reload shows the same result.
//
// A craft is the hull with a loading (Savitsky's inputs derived by the API) or Savitsky's inputs
// typed in directly; "compare with other hulls" adds library hulls, each with its own loading,
// as `cases` of the same job.

import { api, asList } from "../../core/api.js";
import { h, placeholderCard } from "../../core/ui.js";
import { jobRunner, progressBox } from "../../core/jobs.js";
import { hullCrumbs, analysisPage } from "../../core/hull.js";
import { kindSchemas } from "../../forms/schema.js";
import { buildForm } from "./form.js";
import { renderResult } from "./result.js";

export const NAME = "resistance";

export async function render(root, params, ctx) {
  const [hull, library, schemas] = await Promise.all([
    api.getHull(params.id),
    api.listHulls().then((b) => asList(b, "hulls")).catch(() => []),
    kindSchemas(),
  ]);
  if (!ctx.isCurrent()) return null;
  hullCrumbs(ctx, hull, "Resistance");

  const form = buildForm(hull, library, schemas.resistance);
  const results = h("div", { id: "res-results", class: "stack" },
    placeholderCard("No result yet", "Set the loading and the speeds and press “Compute resistance”. Savitsky’s (1964) planing method "
      + "runs on the worker; its progress appears here. For a hull, KG is needed (the centre of gravity above the keel)."));
  const progress = progressBox();
  root.append(...analysisPage(hull, "resistance", { grid: "res-grid", title: "Craft and speeds", sub: "Calm-water resistance and power, Savitsky (1964)", form: form.el, out: [progress.el, results] }));

  const jobs = jobRunner({
    ctx, form, results, progress,
    route: `#/hulls/${encodeURIComponent(hull.id)}/resistance`,
    render: (job, jobId) => renderResult(job.result || {}, jobId, job, { useCraft: (c) => form.useDirect(c) }),
    onErrors: () => form.revealErrors(),
    unstaleOnSubmitError: true,
  });
  form.onSubmit = (body) => jobs.submit(body);
  if (params.jobId) jobs.open(params.jobId);
  return () => jobs.dispose();
}

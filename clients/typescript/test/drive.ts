// Drives the generated TypeScript client against a live server (tests/test_clients_typescript.py):
// plc, report, optimise, batch, a batch job and a plot. Prints one JSON object of what came back;
// the Python test checks the numbers against direct solver calls.
// Usage: tsx test/drive.ts BASE_URL
import { createGearRattleClient, type Schemas } from "../src/index";

const baseUrl = process.argv[2];
if (!baseUrl) throw new Error("usage: drive.ts BASE_URL");
const api = createGearRattleClient(baseUrl);

const model: Schemas["ModelIn"] = {
  delta: 1e-4, kappa: 1e3, beta: 1e-4, epsilon: 2e-5, eta: 0.2, zeta: 0.0,
};
const design: Schemas["DesignIn"] = {
  inertia_x: 0.06, inertia_y: 0.04, damping_x: 2.5e-4, damping_y: 2.5e-4,
  mesh_stiffness: 5.0e7, pitch_radius: 0.05, backlash: 2.0e-5, eccentricity: 1.0e-6,
  speed_rpm: 3000.0,
};

function ok<T>(what: string, r: { data?: T; error?: unknown; response: Response }): T {
  if (r.data === undefined) {
    throw new Error(`${what}: HTTP ${r.response.status} ${JSON.stringify(r.error)}`);
  }
  return r.data;
}

async function main() {
  const out: Record<string, unknown> = {};

  const plc = ok("plc", await api.POST("/v1/plc", { body: { model } }));
  out.plc = { epsilon_crit: plc.epsilon_crit, margin: plc.margin, silent: plc.silent };

  const bad = await api.POST("/v1/plc", { body: { model: { ...model, delta: -1 } } });
  out.plc_422 = { status: bad.response.status, field: bad.error?.detail?.[0]?.field };

  const report = ok("report", await api.POST("/v1/report", { body: { design, m_max: 2 } }));
  out.report = {
    verdict: report.verdict, silent: report.silent, epsilon_crit: report.epsilon_crit,
    eccentricity_crit: report.eccentricity_crit,
    orbits: report.orbits.map((o) => ({
      type: o.type, m: o.m, phase: o.phase, exists: o.exists, admissible: o.admissible,
      sigma: o.sigma,
    })),
  };

  const opt = ok("optimise", await api.POST("/v1/optimise/mass", {
    body: {
      design, objective: "max_epsilon_crit",
      constraints: { max_removal_fraction_x: 0.2, max_removal_fraction_y: 0.2,
        total_change_min: 0.0, total_change_max: 0.0 },
    },
  }));
  out.optimise = {
    status: opt.status, epsilon_crit_before: opt.epsilon_crit_before,
    epsilon_crit_after: opt.epsilon_crit_after, design_optimised: opt.design_optimised,
  };

  const eps = [1e-5, 2e-5, 4e-5];
  const batch = ok("batch", await api.POST("/v1/batch", {
    body: { analysis: "plc", items: eps.map((epsilon) => ({ model: { ...model, epsilon } })) },
  }));
  out.batch = {
    count: batch.count, failed: batch.failed,
    epsilon_crit: (batch.results ?? []).map((r) => ("epsilon_crit" in r ? r.epsilon_crit : null)),
  };

  const job = ok("job", await api.POST("/v1/jobs", {
    body: { kind: "batch", analysis: "plc",
      items: eps.map((epsilon) => ({ model: { ...model, epsilon } })) },
  }));
  let status = job;
  const deadline = Date.now() + 60_000;
  while (status.status === "queued" || status.status === "running") {
    if (Date.now() > deadline) throw new Error("job did not finish in 60 s");
    await new Promise((r) => setTimeout(r, 200));
    status = ok("job status", await api.GET("/v1/jobs/{job_id}", {
      params: { path: { job_id: job.id } },
    }));
  }
  const page = ok("job results", await api.GET("/v1/jobs/{job_id}/results", {
    params: { path: { job_id: job.id } },
  }));
  if (typeof page === "string") throw new Error("expected paged JSON results, got NDJSON");
  out.job = {
    status: status.status, done: status.progress.done, total: status.progress.total,
    epsilon_crit: page.results.map((r) => (r as { epsilon_crit?: number }).epsilon_crit ?? null),
  };

  const plot = await api.POST("/v1/plots/existence", {
    body: { model, grid: 20 }, params: { query: { format: "svg" } }, parseAs: "text",
  });
  out.plot = {
    status: plot.response.status, content_type: plot.response.headers.get("content-type"),
    point: plot.response.headers.get("x-pump-point"),
    starts_with_svg: typeof plot.data === "string" && plot.data.includes("<svg"),
  };

  process.stdout.write(JSON.stringify(out) + "\n");
}

main().catch((err) => {
  process.stderr.write(String(err?.stack ?? err) + "\n");
  process.exit(1);
});

"""Issue 13's report benchmark: seed 002's comparison of four hulls with every analysis (GZ to
180°, resistance sweep, RAOs at three headings, MSI per heading, SGISC level 1: 28 parts),
computed from nothing by ``hullab api`` and one worker on loopback, then its HTML and PDF reports
and its workbook. Fresh data directory per run; prints the median and range of each step.

    python benchmarks/report.py            # 3 runs, 1 worker
    python benchmarks/report.py --runs 5 --workers 2

Target: compute plus reports under 20 s with one worker.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import httpx

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fanout import worker_processes  # noqa: E402
from load import _start_api, free_port  # noqa: E402

from hullab.config import Settings  # noqa: E402


def one_run(tmp: Path, workers: int) -> dict[str, float]:
    settings = Settings(data_dir=tmp, seed_demo_hulls=True)
    settings.ensure_data_dir()
    port = free_port()
    api = _start_api(settings, port, tmp / "api.log")
    base = f"http://127.0.0.1:{port}/api/v1"
    out: dict[str, float] = {}
    try:
        with worker_processes(settings, workers, log_dir=tmp / "logs"), httpx.Client(base_url=base, timeout=300) as http:
            started = time.perf_counter()
            cid = http.post("/comparisons/presets/seed002").raise_for_status().json()["id"]
            while (job := http.get(f"/comparisons/{cid}").json()["job"])["status"] not in ("succeeded", "failed"):
                time.sleep(0.2)
            if job["status"] != "succeeded":
                raise RuntimeError(f"comparison failed: {job['error']}")
            out["compute"] = time.perf_counter() - started
            for name in ("report.html", "report.pdf", "export.xlsx"):
                t = time.perf_counter()
                http.get(f"/comparisons/{cid}/{name}").raise_for_status()
                out[name] = time.perf_counter() - t
            out["total"] = time.perf_counter() - started
    finally:
        api.terminate()
        api.wait(30)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args()
    runs = []
    for i in range(args.runs):
        with tempfile.TemporaryDirectory(prefix="hullab-report-") as tmp:
            runs.append(one_run(Path(tmp), args.workers))
            print(f"run {i + 1}: " + ", ".join(f"{k} {v:.2f} s" for k, v in runs[-1].items()), flush=True)
    print(f"\nseed 002 comparison (4 hulls, every analysis), {args.workers} worker(s), {args.runs} runs [s]:")
    print(f"{'step':12s} {'median':>7s} {'min':>7s} {'max':>7s}")
    for key in runs[0]:
        values = [r[key] for r in runs]
        print(f"{key:12s} {statistics.median(values):7.2f} {min(values):7.2f} {max(values):7.2f}")
    print("target: total under 20 s with one worker")


if __name__ == "__main__":
    main()

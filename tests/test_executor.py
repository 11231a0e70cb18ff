"""comparisons: cached, resumable runs on local processes and on a Dask distributed cluster."""

import dataclasses
import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from cases import builtin_case
from comparisons.runs.cache import run_key
from comparisons.runs.executor import run_jobs
from comparisons.runs.specs import ModelSpec

LUMPED = ModelSpec("lumped")


def short_cases(count):
    base = builtin_case("single-defect")
    simulation = dataclasses.replace(base.simulation, duration_s=0.2, sampling_rate_hz=20_000.0)
    return [
        dataclasses.replace(base, name=f"load-{k}", simulation=simulation,
                            operating=dataclasses.replace(base.operating, radial_load_n=50.0 + 10.0 * k))
        for k in range(count)
    ]


def test_rerunning_a_finished_batch_computes_nothing(tmp_path):
    jobs = [(LUMPED, case) for case in short_cases(4)]
    first = run_jobs(jobs, cache_dir=tmp_path, workers=2)
    second = run_jobs(jobs, cache_dir=tmp_path, workers=2)
    assert (first.computed, second.computed) == (4, 0)
    for a, b in zip(first.responses, second.responses):
        np.testing.assert_array_equal(a.x_m, b.x_m)
    assert [r.case_name for r in second.responses] == [case.name for _, case in jobs]  # job order kept


def test_cache_key_changes_with_any_field_and_model_option():
    case = short_cases(1)[0]
    other = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, first_ball_angle_rad=0.01))
    assert run_key(LUMPED, case) != run_key(LUMPED, other)
    assert run_key(LUMPED, case) != run_key(ModelSpec("lumped", (("deviation_law", "geometric"),)), case)
    assert run_key(LUMPED, case) == run_key(ModelSpec("lumped"), dataclasses.replace(case))


def results_in(cache: Path) -> int:
    """Finished results; a temporary file of a killed write starts with a dot and is never read."""
    return len([p for p in cache.glob("*.npz") if not p.name.startswith(".")])


SWEEP_SCRIPT = """
import sys
sys.path.insert(0, {root!r})
from tests.test_executor import LUMPED, short_cases
from comparisons.runs.executor import run_jobs
batch = run_jobs([(LUMPED, c) for c in short_cases({count})], cache_dir={cache!r}, workers=1)
print("computed", batch.computed)
"""


def test_a_killed_sweep_resumes_where_it_stopped(tmp_path):
    count = 40
    cache = tmp_path / "cache"
    root = str(Path(__file__).resolve().parents[1])
    script = SWEEP_SCRIPT.format(root=root, count=count, cache=str(cache))
    process = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while time.time() < deadline and results_in(cache) < 5:
        time.sleep(0.05)
    process.kill()
    process.wait()
    finished_before = results_in(cache)
    assert 5 <= finished_before < count, "the sweep must be killed halfway for this test to mean anything"
    rerun = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True)
    assert rerun.stdout.strip() == f"computed {count - finished_before}"
    assert results_in(cache) == count


def test_dask_local_cluster_gives_the_local_results(tmp_path):
    from dask import distributed

    jobs = [(LUMPED, case) for case in short_cases(3)]
    local = run_jobs(jobs, workers=1)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        remote = run_jobs(jobs, cache_dir=tmp_path, scheduler=cluster.scheduler_address)
    assert remote.computed == 3
    for a, b in zip(local.responses, remote.responses):
        np.testing.assert_allclose(a.x_m, b.x_m, rtol=0, atol=1e-15)
    assert math.isfinite(remote.responses[0].wall_time_s)

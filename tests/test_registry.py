"""The model registry: a new fidelity plugs in by registering one entry, and cached runs cannot go stale.

The test model is small but real: the healthy shaft on a linear spring whose stiffness varies at
the ball-pass frequency (varying compliance, k(t) = k0 (1 + ε cos 2π f_o t)), integrated by scipy.
Its steady state has a line at f_o with the closed-form amplitude of a parametrically excited
oscillator far below resonance, so the run can be checked against physics, not only plumbing.
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
import sys
import textwrap
from dataclasses import dataclass, field
from importlib import metadata

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from cases import builtin_case, registry
from cases.errors import CaseError, SolverError
from cases.registry import ModelEntry, RegistryError, register, registered_models, unregister
from cases.response import Response, interval_mean_acceleration_m_s2
from comparisons.cli import main
from comparisons.runs import cache as cache_module
from comparisons.runs.cache import cached_run, key_contents, run_key
from comparisons.runs.specs import ModelSpec

TOY = "toy-spring"


@dataclass(frozen=True)
class SpringSettings:
    """Settings of the toy model (every field defaulted, units in the names)."""

    stiffness_n_m: float = field(default=2.0e7, metadata={"help": "mean radial stiffness (N/m)"})
    variation: float = field(default=0.05, metadata={"help": "relative stiffness variation at f_o"})
    fail_at_s: float = field(default=-1.0, metadata={"help": "raise a SolverError at this time (s; < 0: never)"})

    def __post_init__(self) -> None:
        if not 0.0 < self.stiffness_n_m < 1e12:
            raise CaseError(f"stiffness_n_m: {self.stiffness_n_m:g} is outside the allowed range (0, 1e+12)")


def simulate_spring(case, settings: SpringSettings, progress=None) -> Response:
    """m x'' + c x' + k(t) x = F_r along x; y carries gravity on a constant stiffness."""
    op = case.operating
    omega = 2.0 * math.pi * case.outer_race_frequency_hz
    if settings.fail_at_s >= 0.0:
        raise SolverError(case.name, TOY, settings.fail_at_s, "diverged", "reduce variation")

    def rhs(t, state):
        x, y, vx, vy = state
        k = settings.stiffness_n_m * (1.0 + settings.variation * math.cos(omega * t))
        ax = (op.radial_load_n - op.damping_n_s_m * vx - k * x) / op.mass_kg
        ay = (-op.mass_kg * op.gravity_m_s2 - op.damping_n_s_m * vy - settings.stiffness_n_m * y) / op.mass_kg
        return [vx, vy, ax, ay]

    times = np.arange(int(case.simulation.duration_s * case.simulation.sampling_rate_hz) + 1) / case.simulation.sampling_rate_hz
    start = [op.radial_load_n / settings.stiffness_n_m, 0.0, 0.0, 0.0]
    solution = solve_ivp(rhs, (0.0, times[-1]), start, t_eval=times, rtol=1e-10, atol=1e-14, method="DOP853")
    x, y, vx, vy = solution.y
    rate = case.simulation.sampling_rate_hz
    return Response(t_s=times, x_m=x, y_m=y, vx_m_s=vx, vy_m_s=vy,
                    ax_m_s2=interval_mean_acceleration_m_s2(vx, rate), ay_m_s2=interval_mean_acceleration_m_s2(vy, rate),
                    case_name=case.name, model=TOY, settings=dataclasses.asdict(settings))


@pytest.fixture
def toy_model(tmp_path):
    """The toy model registered from a package of its own (so its source can be edited), removed after."""
    package = tmp_path / "toy_spring_pkg"
    package.mkdir()
    (package / "__init__.py").write_text('"""Toy model source (hashed into cache keys)."""\nVERSION = 1\n')
    sys.path.insert(0, str(tmp_path))
    entry = register(ModelEntry(name=TOY, settings_type=SpringSettings, simulate=simulate_spring,
                                source_packages=("toy_spring_pkg",), engine_versions=lambda: {"scipy": "test"},
                                description="linear varying-compliance shaft"))
    cache_module.source_hash.cache_clear()
    yield entry, package
    unregister(TOY)
    sys.path.remove(str(tmp_path))
    cache_module.source_hash.cache_clear()


def short_case():
    case = builtin_case("healthy")
    return dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=0.2, transient_s=0.05))


def test_built_in_models_come_from_entry_points():
    models = registered_models()
    assert {"lumped", "multibody"} <= set(models)
    for entry in models.values():
        assert dataclasses.is_dataclass(entry.default_settings())


def test_a_registered_model_runs_through_compare_without_touching_other_files(toy_model, tmp_path):
    out = tmp_path / "report"
    assert main(["compare", "healthy", "--models", f"{TOY},lumped", "--out", str(out), "--workers", "1",
                 "--variation", "0.1"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert f"{TOY}-variation=0.1" in json.dumps(summary)  # the label is the model plus its non-default fields


def test_the_toy_line_at_f_o_matches_the_closed_form(toy_model):
    """Far below resonance x ≈ F / k(t) = x0 (1 - ε cos ωt + ...): acceleration line ε x0 ω² (1 + O(ε², (ω/ω_n)²)).

    ω/ω_n = 2π 107.5 / sqrt(2e7 / 2.34) = 0.23, so the quasi-static amplitude is 5 % low; held to 8 %.
    """
    from cases.lines import line_amplitudes

    case = short_case()
    settings = SpringSettings()
    response = simulate_spring(case, settings)
    lines = line_amplitudes(response.ax_m_s2, response.sampling_rate_hz, case.outer_race_frequency_hz, (1,),
                            case.simulation.transient_s)
    x0 = case.operating.radial_load_n / settings.stiffness_n_m
    omega = 2.0 * math.pi * case.outer_race_frequency_hz
    assert lines.amplitude(1) == pytest.approx(settings.variation * x0 * omega**2, rel=0.08)


def test_generated_option_names_the_flag_in_its_error(toy_model, capsys):
    assert main(["compare", "healthy", "--models", TOY, "--out", "unused", "--stiffness-n-m", "-5"]) == 2
    assert "--stiffness-n-m: -5 is outside the allowed range" in capsys.readouterr().err


def test_a_failed_run_exits_3_naming_case_model_time_and_remedy(toy_model, capsys, tmp_path):
    assert main(["compare", "healthy", "--models", TOY, "--out", str(tmp_path / "o"), "--workers", "1",
                 "--fail-at-s", "0.0125"]) == 3
    messages = [line for line in capsys.readouterr().err.splitlines() if line.startswith("bearing-xcheck")]
    assert len(messages) == 1 and "Traceback" not in messages[0]  # one line (the rest of stderr is the progress bar)
    assert all(part in messages[0] for part in ("'healthy'", TOY, "0.0125 s", "reduce variation"))
    assert not (tmp_path / "o").exists()


def test_rerun_computes_nothing_and_the_key_contents_sit_beside_the_run(toy_model, tmp_path):
    spec, case = ModelSpec(TOY), short_case()
    assert cached_run(spec, case, tmp_path).computed
    assert not cached_run(spec, case, tmp_path).computed
    contents = json.loads((tmp_path / f"{run_key(spec, case)}.json").read_text())
    assert contents["settings"] == dataclasses.asdict(SpringSettings())
    assert set(contents["source_sha256"]) == {"cases", "toy_spring_pkg"}
    assert contents["engine_versions"] == {"scipy": "test"}


def test_a_changed_settings_default_recomputes(toy_model, tmp_path):
    entry, _ = toy_model
    case = short_case()
    assert cached_run(ModelSpec(TOY), case, tmp_path).computed

    @dataclass(frozen=True)
    class StifferDefault(SpringSettings):
        stiffness_n_m: float = 2.5e7

    register(dataclasses.replace(entry, settings_type=StifferDefault))
    assert cached_run(ModelSpec(TOY), case, tmp_path).computed


def test_a_changed_source_file_of_the_model_recomputes(toy_model, tmp_path):
    _, package = toy_model
    case, cache = short_case(), tmp_path / "cache"
    before = key_contents(ModelSpec(TOY), case)["source_sha256"]["toy_spring_pkg"]
    assert cached_run(ModelSpec(TOY), case, cache).computed
    (package / "kernel.py").write_text(textwrap.dedent('"""A new kernel file."""\n'))
    cache_module.source_hash.cache_clear()  # a new process sees the edited source
    assert key_contents(ModelSpec(TOY), case)["source_sha256"]["toy_spring_pkg"] != before
    assert cached_run(ModelSpec(TOY), case, cache).computed


@pytest.fixture
def fresh_registry(monkeypatch):
    """An empty registry that has not read its entry points yet (the real one is restored after)."""
    monkeypatch.setattr(registry, "_REGISTERED", {})
    monkeypatch.setattr(registry, "_LOADED", False)


def entry_points_of(monkeypatch, *values: str) -> None:
    points = [metadata.EntryPoint(f"model{index}", value, registry.ENTRY_POINT_GROUP) for index, value in enumerate(values)]
    monkeypatch.setattr(registry.metadata, "entry_points", lambda group: points if group == registry.ENTRY_POINT_GROUP else [])


@pytest.mark.parametrize("bad, message", [
    ("no_such_package_xyz.entry:MODEL", r"failed to load: ModuleNotFoundError: No module named 'no_such_package_xyz'"),
    ("cases.registry:ENTRY_POINT_GROUP", r"is not a ModelEntry \(got str\)"),
])
def test_a_failing_entry_point_registers_no_model_and_names_itself(fresh_registry, monkeypatch, bad, message):
    """The first entry point loads fine; the second fails: neither is registered, and the next call tries again."""
    entry_points_of(monkeypatch, "lumped.entry:MODEL", bad)
    with pytest.raises(RegistryError, match=rf"^entry point 'model1' = {re.escape(repr(bad))} of bearing_xcheck\.models "
                                            rf"(.*){message}(.*); no model was registered$"):
        registered_models()
    assert registry._REGISTERED == {} and not registry._LOADED
    entry_points_of(monkeypatch, "lumped.entry:MODEL")
    assert list(registered_models()) == ["lumped"]


def test_built_in_models_come_first_and_a_run_time_model_keeps_its_entry(fresh_registry, monkeypatch, toy_model):
    entry, _ = toy_model
    shadow = dataclasses.replace(entry, name="lumped")
    register(shadow)
    entry_points_of(monkeypatch, "lumped.entry:MODEL", "multibody.entry:MODEL")
    models = registered_models()
    assert list(models)[:3] == ["lumped", "multibody", TOY]
    assert models["lumped"] is shadow


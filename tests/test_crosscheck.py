"""End to end: both fidelities on the paper's validation cases (short runs), the regression check,
and a deliberately mismatched pair that the check must catch."""

import dataclasses
import json

import pytest

from cases import builtin_case
from comparisons.cli.commands import main
from comparisons.runs import cache as cache_module

SHORT = """
name = "{name}-short"
base = "paper-6205"
{defects}
[simulation]
duration_s = 0.16     # >= 10 ball-pass periods and >= 0.1 s after the transient
transient_s = 0.05    # the multibody response is periodic from ~0.05 s on
"""


def short_case_file(tmp_path, name):
    case = builtin_case(name)
    defects = "\n".join(
        f"[[defects]]\nangle_deg = {d.angle_deg!r}\nwidth_mm = {d.width_m * 1e3!r}\ndepth_mm = {d.depth_m * 1e3!r}"
        for d in case.defects
    )
    path = tmp_path / f"{name}.toml"
    path.write_text(SHORT.format(name=name, defects=defects))
    return str(path)


@pytest.fixture(scope="module")
def validation(tmp_path_factory):
    folder = tmp_path_factory.mktemp("xcheck")
    files = [short_case_file(folder, n) for n in ("two-defects-20deg", "three-defects-13.33deg")]
    out = folder / "report"
    assert main(["compare", *files, "--out", str(out), "--cache", str(folder / "cache")]) == 0
    return folder, files, json.loads((out / "summary.json").read_text())


def dominant_x(summary_case, source):
    return next(
        m["value"] for m in summary_case["metrics"]
        if m["metric"] == "dominant_order" and m["direction"] == "x" and m["source"] == source
    ), next(
        m["reference_value"] for m in summary_case["metrics"]
        if m["metric"] == "dominant_order" and m["direction"] == "x" and m["source"] == source
    )


def test_validation_cases_dominant_orders_agree_between_fidelities(validation):
    _, _, summary = validation
    by_name = {c["case"]["name"]: c for c in summary["cases"]}
    assert set(by_name["two-defects-20deg-short"]["sources"]) == {"lumped", "multibody"}
    assert dominant_x(by_name["two-defects-20deg-short"], "multibody") == (2.0, 2.0)
    assert dominant_x(by_name["three-defects-13.33deg-short"], "multibody") == (3.0, 3.0)
    assert summary["passed"], [m for c in summary["cases"] for m in c["metrics"] if m["passed"] is False]


def test_check_exits_0_when_the_fidelities_agree(validation, capsys):
    folder, files, _ = validation
    assert main(["check", *files, "--cache", str(folder / "cache")]) == 0
    assert "all agree" in capsys.readouterr().out


def test_check_exits_1_naming_the_line_when_multibody_has_one_notch_less(validation, capsys, monkeypatch):
    folder, files, _ = validation
    real_run = cache_module.run_model

    def one_notch_multibody(spec, case, progress=None):
        if spec.model == "multibody":
            case = dataclasses.replace(case, defects=case.defects[:1])
        return real_run(spec, case, progress)

    monkeypatch.setattr(cache_module, "run_model", one_notch_multibody)
    assert main(["check", files[0], "--workers", "1"]) == 1
    printed = capsys.readouterr().out
    assert "FAIL two-defects-20deg-short | multibody vs lumped | x | lines | dominant_order = 3" in printed
    assert "line 2 f_o | signature_difference" in printed

"""The command line and the model registry start without loading any engine.

Listing the models, building every generated option and printing ``--help`` must not import
Exudyn, numba, scipy, matplotlib, trimesh or manifold3d (each is loaded when a model runs, a
signal is filtered, a constant or an equilibrium is solved, or a figure or mesh is made; together
they were 3 of the 3.5 s the help took), and a machine without Exudyn still lists the multibody model and says why it
cannot run. Checked by ``sys.modules`` in a new interpreter (a test process has most of them
loaded already); the start-up time itself is measured by ``benchmarks/cli_startup.py``.
Each subprocess takes about 1 s.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ENGINES = ("exudyn", "numba", "scipy", "matplotlib", "trimesh", "manifold3d")


def run_python(code: str) -> dict:
    """Run ``code`` in a new interpreter from the project root; the JSON it prints last."""
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.strip().splitlines()[-1])


LOADED = f"sorted({{m.split('.')[0] for m in sys.modules}} & set({ENGINES!r}))"


def test_listing_the_models_and_printing_the_help_import_no_engine():
    found = run_python(f"""
import contextlib, io, json, sys
from cases.registry import registered_models
names = list(registered_models())
after_registry = {LOADED}
from comparisons.cli import main
with contextlib.redirect_stdout(io.StringIO()) as text, contextlib.suppress(SystemExit):
    main(["--help"])
print(json.dumps({{"names": names, "after_registry": after_registry, "after_help": {LOADED},
                  "help_lists_models": all(name in text.getvalue() for name in names)}}))
""")
    assert found["names"][:2] == ["lumped", "multibody"]
    assert found["after_registry"] == [] and found["after_help"] == []
    assert found["help_lists_models"]


def test_without_exudyn_the_multibody_model_is_listed_and_refused_with_the_reason():
    """Exudyn made unfindable: ``find_spec`` returns None for it and importing it fails."""
    found = run_python("""
import importlib.util, json, sys
real_find_spec = importlib.util.find_spec
importlib.util.find_spec = lambda name, *rest: None if name == "exudyn" else real_find_spec(name, *rest)
sys.modules["exudyn"] = None  # import exudyn raises ImportError from here on
from cases import builtin_case
from cases.errors import CaseError
from cases.registry import model_entry, registered_models
from comparisons.cli.commands import build_parser
from comparisons.runs.specs import ModelSpec, available_models, run_model
build_parser()
try:
    run_model(ModelSpec("multibody"), builtin_case("healthy"))
    refusal = None
except CaseError as error:
    refusal = str(error)
print(json.dumps({"registered": list(registered_models()), "available": available_models(),
                  "reason": model_entry("multibody").unavailable_reason(), "refusal": refusal}))
""")
    assert "multibody" in found["registered"]
    assert "multibody" not in found["available"] and "lumped" in found["available"]
    assert found["reason"] == "Exudyn is not installed (pip install exudyn)"
    assert found["refusal"] == "model: multibody cannot run here: Exudyn is not installed (pip install exudyn)"

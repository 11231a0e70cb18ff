"""Layers import downward only, and the two fidelities never import each other."""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PROJECT_PACKAGES = {"cases", "lumped", "meshes", "multibody", "contact", "comparisons"}
ALLOWED = {
    "cases": set(),
    "lumped": {"cases"},
    "meshes": {"cases"},
    "multibody": {"cases", "meshes"},
    "contact": {"cases", "meshes"},
    "comparisons": {"cases", "lumped", "meshes", "multibody", "contact"},
}


def imported_project_packages(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.add(node.module.split(".")[0])
    return found & PROJECT_PACKAGES


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_package_imports_only_the_layers_below(package):
    folder = ROOT / package
    assert folder.is_dir(), f"{package}/ is missing"
    violations = {
        str(path.relative_to(ROOT)): sorted(imported_project_packages(path) - ALLOWED[package] - {package})
        for path in folder.rglob("*.py")
    }
    assert not {k: v for k, v in violations.items() if v}

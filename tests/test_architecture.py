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


MODEL_TEST_PREFIXES = ("test_lumped", "test_deviation_laws", "test_multibody", "test_meshes", "test_heightfield", "test_contact")


def test_the_models_tests_do_not_import_the_top_layer():
    """A model's tests stand on the layers the model stands on (line estimation is in cases)."""
    offending = {
        path.name: sorted(imported_project_packages(path) & {"comparisons"})
        for path in (ROOT / "tests").glob("test_*.py")
        if path.name.startswith(MODEL_TEST_PREFIXES)
    }
    assert not {name: found for name, found in offending.items() if found}


MAX_MODULE_LINES = 400


def test_no_module_is_longer_than_400_lines():
    too_long = {
        str(path.relative_to(ROOT)): count
        for package in PROJECT_PACKAGES
        for path in (ROOT / package).rglob("*.py")
        if (count := len(path.read_text(encoding="utf-8").splitlines())) > MAX_MODULE_LINES
    }
    assert not too_long


def _module_names() -> dict[str, Path]:
    names = {}
    for package in PROJECT_PACKAGES:
        for path in (ROOT / package).rglob("*.py"):
            parts = path.relative_to(ROOT).with_suffix("").parts
            names[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return names


def _imported_modules(path: Path, modules: dict[str, Path]) -> set[str]:
    """Project modules ``path`` imports anywhere (inside functions too), except under ``if TYPE_CHECKING``."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    typing_only = {
        id(inner) for node in ast.walk(tree)
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING"
        for inner in ast.walk(node)
    }
    found = set()
    for node in ast.walk(tree):
        if id(node) in typing_only:
            continue
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found |= {f"{node.module}.{alias.name}" if f"{node.module}.{alias.name}" in modules else node.module
                      for alias in node.names}
    return found & set(modules)


def test_no_two_modules_import_each_other_even_lazily():
    """An import cycle through a function-level import (multibody.entry -> simulate -> entry) counts too."""
    modules = _module_names()
    graph = {name: _imported_modules(path, modules) - {name} for name, path in modules.items()}
    cycles, state, stack = [], {}, []

    def visit(name: str) -> None:
        state[name] = "open"
        stack.append(name)
        for imported in sorted(graph[name]):
            if state.get(imported) == "open":
                cycles.append(" -> ".join(stack[stack.index(imported):] + [imported]))
            elif imported not in state:
                visit(imported)
        stack.pop()
        state[name] = "done"

    for name in sorted(graph):
        if name not in state:
            visit(name)
    assert not cycles

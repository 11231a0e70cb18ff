"""The README opens with the two set-up commands, and CI runs exactly those."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def readme_commands() -> list[str]:
    text = (ROOT / "README.md").read_text()
    block = text.split("```bash\n", 1)[1].split("```", 1)[0]
    return [line for line in block.splitlines() if line.strip()]


def test_readme_opens_with_two_commands_install_and_run_then_test():
    first, second = readme_commands()
    assert first.endswith("bearing-xcheck")
    assert "pytest" in second
    assert "pip install" in first and "pip install" in second


def test_ci_runs_the_readme_test_command():
    ci = (ROOT / ".ci" / "run").read_text()
    assert readme_commands()[1] in ci


def test_ci_installs_nothing_by_hand_before_the_readme_commands():
    """A fresh machine needs only the README's commands: the browser test brings its browser."""
    ci = (ROOT / ".ci" / "run").read_text()
    before = ci.split(readme_commands()[1], 1)[0]
    commands = [line for line in before.splitlines() if line.strip() and not line.lstrip().startswith("#")]
    assert not [line for line in commands if any(tool in line for tool in ("apt-get", "apt ", "pip install", "dnf", "yum"))]

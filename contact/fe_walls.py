"""The FE walls' model of one through notch, built once per (geometry, notch, settings) and cached.

``walls_model(case, notch)`` -> ``ModeCompliance`` of the section (``contact.fe_mesh``) by
``contact.fe_compliance``, stored as ``<key>.npz`` in ``default_cache_dir()`` (or
``$BEARING_XCHECK_FE_CACHE``), written atomically (``cases.atomic_io``) like the height field.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from cases.atomic_io import atomic_path
from cases.case import Case
from cases.defects import Notch
from cases.errors import CaseError
from contact.fe_compliance import ModeCompliance, mode_compliance
from contact.fe_mesh import SectionSettings, notch_section

CACHE_ENV = "BEARING_XCHECK_FE_CACHE"
"""Environment variable naming the cache folder (default ``~/.cache/bearing-xcheck/fe-walls``)."""
CACHE_VERSION = 1
"""Part of every key: raise it when the model's numbers change for the same settings."""


@dataclass(frozen=True)
class FeSettings:
    """The section's grading (``SectionSettings``), the period across the groove ``period_m`` (m)
    and the Fourier modes kept, n = 0..``modes`` (k_max = 2π modes / period).

    Defaults: 2.5 mm is twice the sweep grid's width across the groove (±0.59 mm at the 6205's
    static approach); block and period doubled move single-defect's entry-edge load +0.22 % and its
    load loss -0.49 %; modes 0..24 (k_max = 60 /mm) against 0..2: 0.19 % and 0.10 %
    (tests/test_contact_fe_slow.py). Built in 97 s of CPU (benchmarks/contact_fe_speed.py)."""

    section: SectionSettings = field(default_factory=SectionSettings)
    period_m: float = 2.5e-3
    modes: int = 24

    def __post_init__(self) -> None:
        if not isinstance(self.modes, int) or not 1 <= self.modes <= 400:
            raise CaseError(f"contact.fe.modes: {self.modes!r} is outside the allowed range [1, 400]")
        if not 0.0 < self.period_m <= 0.1:
            raise CaseError(f"contact.fe.period_m: {self.period_m!r} is outside the allowed range (0, 0.1] m")


def default_cache_dir() -> Path:
    return Path(os.environ.get(CACHE_ENV, Path.home() / ".cache" / "bearing-xcheck" / "fe-walls"))


def walls_key(case: Case, notch: Notch, edges_m: tuple[float, float], settings: FeSettings) -> str:
    entry, exit_ = edges_m
    document = {"version": CACHE_VERSION, "modulus_pa": case.geometry.elastic_modulus_pa,
                "poisson": case.geometry.poisson_ratio, "edges_m": [entry, exit_], "depth_m": notch.depth_m,
                "settings": asdict(settings)}
    return hashlib.sha256(json.dumps(document, sort_keys=True).encode()).hexdigest()[:24]


def walls_model(case: Case, notch: Notch, edges_m: tuple[float, float], settings: FeSettings = FeSettings(),
                cache_dir: Path | str | None = None, use_cache: bool = True,
                progress: Callable[[int], None] | None = None) -> ModeCompliance:
    """The notched and intact ring's strip compliance around ``notch`` (a through notch of ``case``'s
    outer ring whose walls are at ``edges_m``, arc length at R_o from its centre), from the cache if it
    holds it, else built (one to a few minutes) and stored."""
    if not isinstance(notch, Notch) or not notch.is_through:
        raise CaseError(f"contact.compliance: 'fe' needs a through notch (its section is the same across the "
                        f"groove), got {notch.label()}")
    path = Path(cache_dir or default_cache_dir()) / f"{walls_key(case, notch, edges_m, settings)}.npz"
    if use_cache and path.exists():
        try:
            with np.load(path) as stored:
                return ModeCompliance(stored["edges_m"], stored["surface"], float(stored["period_m"]),
                                      stored["notched"], stored["intact"])
        except (OSError, KeyError, ValueError, TypeError):
            pass  # a damaged cache file is rebuilt below
    entry, exit_ = edges_m
    section = notch_section(entry, exit_, notch.depth_m, settings.section)
    geometry = case.geometry
    model = mode_compliance(section, geometry.elastic_modulus_pa, geometry.poisson_ratio, settings.period_m,
                            settings.modes, progress)
    if use_cache:
        with atomic_path(path) as temporary:
            np.savez(temporary, edges_m=model.edges_m, surface=model.surface, period_m=model.period_m,
                     notched=model.notched, intact=model.intact)
    return model

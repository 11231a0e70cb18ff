"""The ``contact`` report: Hertz checks of the half-space solver, pressure fields, the edge sweeps of
every contact law and their differences (``contact.md``, ``contact.html``, ``contact.json``).

``contact.json`` (SI units): ``case``; ``hertz``, one entry per contact (outer, inner) and load
with ``approach_m``, ``semi_major_m``, ``semi_minor_m``, ``peak_pressure_pa`` each as
``{"half_space", "hertz"}``; ``edge``, the notch sweep: ``position_m`` and ``load_n`` with one curve
per law (``half_space``, ``lumped-<law>``, ``multibody-planar``, ``multibody-mesh3d-<footprint>``),
``half_space`` with the sweep's own figures and ``entry_edge_load_n`` (the ball centred on the entry
edge, the pressure picture's field), ``differences`` per law, ``left_out`` (law -> reason),
``footprint_decision``; with the FE walls' reference (issue 20, a through notch) also
``load_n["fe_walls"]``, ``fe_differences`` and ``fe_walls`` with its ``entry_edge_load_n``; ``pit_edge``,
the same for the case's round pit when it has one.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from matplotlib.figure import Figure

from cases.case import Case
from comparisons.reports.bundle import report_bundle
from comparisons.reports.figures import plt
from comparisons.studies.contact_laws import (
    CONTACT_LAW_HEADER,
    FE_WALLS,
    HALF_SPACE,
    REFERENCE_NAMES,
    LawComparison,
    contact_law_rows,
    contact_law_table,
)
from contact import HertzCheck, edge_solution, healthy_solution, hertz_check
from contact.solver import ContactSolution

HERTZ_LOADS_N = (5.0, 20.0, 49.0, 60.0)
"""The issue's check loads (N): a light ball, a mid one, the 6205's largest static ball load, above it."""
RACEWAYS = ("outer", "inner")


def hertz_checks(case: Case, extra_load_n: float | None = None) -> list[HertzCheck]:
    """Half-space vs Hertz, outer and inner, at ``HERTZ_LOADS_N`` and ``extra_load_n`` (N)."""
    loads = sorted({*HERTZ_LOADS_N, *([extra_load_n] if extra_load_n is not None else [])})
    return [hertz_check(case, raceway, load) for raceway in RACEWAYS for load in loads]


def pressure_figure(solution: ContactSolution, title: str, edges_m: Sequence[float] = ()) -> Figure:
    """The pressure field (GPa) over the contact plane (mm; x rolling, y across the groove)."""
    grid = solution.grid
    figure, axis = plt.subplots(figsize=(7.0, 4.2), constrained_layout=True)
    x, y = grid.rolling_m * 1e3, grid.axial_m * 1e3
    image = axis.pcolormesh(x, y, solution.pressure_pa.T / 1e9, shading="nearest", cmap="viridis")
    for edge in edges_m:
        if x[0] <= edge * 1e3 <= x[-1]:
            axis.axvline(edge * 1e3, color="white", linestyle="--", linewidth=0.8)
    figure.colorbar(image, ax=axis, label="pressure (GPa)")
    axis.set(xlabel="x along the rolling direction (mm)", ylabel="y across the groove (mm)",
             title=f"{title}: {solution.load_n:.3g} N, peak {solution.peak_pressure_pa / 1e9:.3g} GPa")
    return figure


def load_figure(comparison: LawComparison) -> Figure:
    """Load against position of every law across one defect (edges dashed)."""
    figure, axis = plt.subplots(figsize=(9.0, 5.0), constrained_layout=True)
    positions_mm = comparison.positions_m * 1e3
    axis.plot(positions_mm, comparison.half_space.load_n, color="black", linewidth=2.4, label="half-space (reference)")
    if comparison.fe_walls is not None:
        axis.plot(positions_mm, comparison.fe_walls.load_n, color="dimgrey", linewidth=2.4, linestyle="-.",
                  label="FE walls (reference)")
    for law, load in comparison.curves.items():
        style = "-" if law.startswith("multibody") else "--"
        axis.plot(positions_mm, load, style, linewidth=1.2, label=law)
    for edge in comparison.half_space.edges_m:
        axis.axvline(edge * 1e3, color="grey", linestyle=":", linewidth=0.8)
    axis.set(xlabel="ball position s from the defect centre (mm)", ylabel="ball load Q (N)",
             title=f"{comparison.defect.label()}: load at δ_o = {comparison.half_space.approach_m * 1e6:.3f} µm")
    axis.legend(fontsize=8)
    return figure


def contact_summary(case: Case, checks: Sequence[HertzCheck], comparisons: Sequence[LawComparison],
                    entry_edge_load_n: Sequence[dict[str, float]]) -> dict[str, object]:
    """``contact.json``'s content (see the module docstring); ``entry_edge_load_n``: per comparison,
    each reference's load with the ball centred on the defect's entry edge (N)."""
    summary: dict[str, object] = {"case": case.name, "hertz": [check.as_record() for check in checks]}
    for comparison, edge_loads in zip(comparisons, entry_edge_load_n, strict=True):
        key = "pit_edge" if comparison.defect.shape_name == "pit" else "edge"
        record = comparison.as_record()
        for reference, load_n in edge_loads.items():
            record[reference]["entry_edge_load_n"] = load_n
        summary[key] = record
    return summary


def _hertz_table(checks: Sequence[HertzCheck]) -> list[list[str]]:
    rows = []
    for check in checks:
        cells = [f"{100 * pair.relative_difference:+.2f}" for pair in check.pairs.values()]
        rows.append([check.raceway, f"{check.load_n:g}", *cells, str(check.solution.iterations)])
    return rows


def write_contact_report(case: Case, checks: Sequence[HertzCheck], comparisons: Sequence[LawComparison],
                         out_dir: Path) -> list[Path]:
    """contact.md / .html / .json and the figures in ``out_dir``, staged (a failure leaves it as it was)."""
    with report_bundle(out_dir, f"Contact laws against the elastic half-space: {case.name}", "contact", "contact.json") as bundle:
        document = bundle.document
        document.heading("Half-space solver against Hertz")
        document.paragraph("Relative difference half-space / Hertz - 1 (%), healthy 6205 contacts; the gate is 1 %.")
        document.table(["contact", "load (N)", "approach (%)", "semi-major axis (%)", "semi-minor axis (%)",
                        "peak pressure (%)", "CG iterations"], _hertz_table(checks))
        healthy = healthy_solution(case, "outer", comparisons[0].half_space.healthy_load_n)
        bundle.figure("pressure-healthy", pressure_figure(healthy, "healthy outer contact"),
                      "pressure field, healthy raceway, at the most loaded ball's static load")
        document.heading("Edge sweeps")
        document.paragraph(
            "The most loaded ball held at its static outer approach δ_o while its centre crosses the defect; every "
            "law at the same positions and δ_o, each computed by its model's own code. Differences are against the "
            "half-space curve Q_hs; the load loss is ∫(Q_healthy - Q) ds with each law's own healthy load. The "
            "half-space treats the defect as a gap in intact material: its walls cannot bulge into it (no free-edge "
            "compliance), so it overstates the edge's stiffness and its load loss is a lower bound of the elastic one. "
            "The FE walls' reference (a through notch) adds what the walls give way: the notched ring's compliance "
            "minus the intact ring's by finite elements (issue 20); its verdicts say so.")
        edge_loads = []
        for comparison in comparisons:
            name = comparison.defect.shape_name
            document.heading(comparison.defect.label(), 3)
            bundle.figure(f"load-vs-position-{name}", load_figure(comparison), "ball load against position, every law")
            entry, _ = comparison.half_space.edges_m
            references = {HALF_SPACE: "half-space"} if comparison.fe_walls is None else {HALF_SPACE: "half-space",
                                                                                        FE_WALLS: "fe"}
            loads = {}
            for reference, compliance in references.items():
                solution = edge_solution(comparison.case, comparison.defect, comparison.raceway, entry,
                                         comparison.half_space.approach_m, comparison.grid, compliance)
                loads[reference] = solution.load_n
                suffix = "" if reference == HALF_SPACE else "-fe-walls"
                bundle.figure(f"pressure-{name}-edge{suffix}",
                              pressure_figure(solution, f"ball centre on the entry edge ({REFERENCE_NAMES[reference]})",
                                              [e - entry for e in comparison.half_space.edges_m]),
                              f"pressure field with the ball centre on the defect's entry edge, {REFERENCE_NAMES[reference]}")
            edge_loads.append(loads)
            document.paragraph(f"Half-space raceway: {comparison.raceway_source}.")
            document.table(CONTACT_LAW_HEADER, contact_law_table(contact_law_rows([comparison])))
            for difference in (*comparison.differences, *comparison.fe_differences):
                document.paragraph(difference.verdict())
            for law, reason in comparison.left_out.items():
                document.paragraph(f"{law} left out: {reason}")
            decision = comparison.footprint_decision()
            if decision is not None:
                document.paragraph(str(decision["sentence"]))
        bundle.summary = contact_summary(case, checks, comparisons, edge_loads)
    return bundle.written

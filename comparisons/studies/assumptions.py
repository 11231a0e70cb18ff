"""One case through each contact-model assumption: what each changes at f_o..3f_o, and how it
moves the agreement with the multibody reference (or the lumped default where none is installed)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from cases.builtin import BUILTIN_CASES, CWRU_LOAD_STATE, LOAD_STATE_SUFFIX, load_state_name
from cases.case import Case
from cases.registry import model_entry
from comparisons.agreement.metrics import compare_sources
from comparisons.agreement.sources import ProcessedSource, process_sources, source_from_response
from comparisons.reports.bundle import report_bundle
from comparisons.reports.figures import plt
from comparisons.runs.executor import run_jobs
from comparisons.runs.specs import ModelSpec, available_models

DAMPING_N_S_M = (100.0, 400.0)
ECCENTRICITY_M = (-1e-6, 1e-6, 2e-6)  # e < 0: preload, e > 0: clearance (eq. 4)


@dataclass(frozen=True)
class Variant:
    """One assumption changed from the default: its group, label, model and case."""

    group: str
    label: str
    spec: ModelSpec
    case: Case


def _model_variants(model: str, case: Case) -> list[Variant]:
    """The registered model's default, then each value of each of its assumption fields."""
    entry = model_entry(model)
    found = [Variant(model, ModelSpec(model).label, ModelSpec(model), case)]
    defaults = entry.default_settings()
    fields = {f.name: f for f in dataclasses.fields(entry.settings_type)}
    for name, values in entry.assumption_fields:
        choices = values if values is not None else fields[name].metadata.get("choices", ())
        for value in choices:
            if value != getattr(defaults, name):
                found.append(Variant(name.replace("_", " "), f"{name} = {value}", ModelSpec.of(model, **{name: value}), case))
    return found


LUMPED_3DOF = ModelSpec("lumped", (("degrees_of_freedom", 3),))
MULTIBODY = "multibody"
MESH3D = ModelSpec(MULTIBODY, (("outer", "mesh3d"), ("cage", "kinematic")))
"""The multibody model that carries an axial load (mesh3d with the kinematic cage; its defaults)."""


def radial_only(case: Case) -> Case:
    """The case without its load state: the built-in radial-only twin of a ``-axial`` CWRU case,
    else the case with no axial load and no diametral clearance."""
    if case.name.endswith(LOAD_STATE_SUFFIX) and case.name.removesuffix(LOAD_STATE_SUFFIX) in BUILTIN_CASES:
        return BUILTIN_CASES[case.name.removesuffix(LOAD_STATE_SUFFIX)].case
    return replace(case, geometry=replace(case.geometry, diametral_clearance_m=0.0),
                   operating=replace(case.operating, axial_load_n=0.0))


def identified_load_state(case: Case) -> Case:
    """The case with the CWRU rig's identified load state: a CWRU case's built-in ``-axial`` twin
    (its own axial load, the pit turned with the load direction), else P_d and the OR007 F_a of
    ``cases.builtin.CWRU_LOAD_STATE`` on the same 6205 (the rig's load direction is not carried over)."""
    twin = BUILTIN_CASES.get(load_state_name(case.name))
    if twin is not None:
        return replace(twin.case, name=case.name)
    return replace(case, geometry=replace(case.geometry, diametral_clearance_m=CWRU_LOAD_STATE.clearance_m),
                   operating=replace(case.operating, axial_load_n=CWRU_LOAD_STATE.or007_axial_load_n))


def _identified_label(loaded: Case) -> str:
    return (f"P_d {loaded.geometry.diametral_clearance_m * 1e6:.3g} µm, F_a {loaded.operating.axial_load_n:.3g} N "
            "(CWRU identified)")


def _load_state_variants(case: Case) -> list[Variant]:
    """Lumped 3-DOF without an axial load (the 2-DOF model to 1e-13) and with the identified load state."""
    loaded = identified_load_state(case)
    return [Variant("load state", "3-DOF, no axial load", LUMPED_3DOF, case),
            Variant("load state", f"3-DOF, {_identified_label(loaded)}", LUMPED_3DOF, loaded)]


def _multibody_load_state_variant(case: Case) -> list[Variant]:
    """mesh3d with the identified load state (its radial-only row is the multibody default); none without
    the multibody model. After the multibody rows: the first of them stays the reference."""
    if MULTIBODY not in available_models():
        return []
    loaded = identified_load_state(case)
    return [Variant("load state", f"mesh3d, {_identified_label(loaded)}", MESH3D, loaded)]


def variants(case: Case, include_multibody: bool = True) -> list[Variant]:
    """The default lumped model, then one variant per assumption (the lumped model's assumption
    fields, damping, clearance, load state); then every other available model's default and
    assumption fields and mesh3d's load-state row (where wanted). A case with an axial load or clearance is taken radial-only
    (``radial_only``) for every row but the load-state ones."""
    case = radial_only(case)
    found = _model_variants("lumped", case)
    found[0] = replace(found[0], group="default")
    lumped = found[0].spec
    for damping in DAMPING_N_S_M:
        changed = replace(case, operating=replace(case.operating, damping_n_s_m=damping))
        found.append(Variant("damping", f"c = {damping:g} N s/m", lumped, changed))
    for eccentricity in ECCENTRICITY_M:
        changed = replace(case, operating=replace(case.operating, eccentricity_m=eccentricity))
        kind = "preload" if eccentricity < 0 else "clearance"
        found.append(Variant("clearance", f"e = {eccentricity * 1e6:+g} µm ({kind})", lumped, changed))
    found += _load_state_variants(case)
    if include_multibody:
        for model in available_models():
            if model != "lumped":
                found += [replace(v, group=model) for v in _model_variants(model, case)]
        found += _multibody_load_state_variant(case)
    return found


@dataclass(frozen=True)
class AssumptionRow:
    variant: Variant
    processed: ProcessedSource
    change_percent: np.ndarray
    signature_difference: float
    same_dominant: bool


def run_assumptions(
    case: Case,
    include_multibody: bool = True,
    cache_dir: Path | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> tuple[list[AssumptionRow], str]:
    """Every variant on the executor; returns the rows and the name of the reference."""
    found = variants(case, include_multibody)
    case = found[0].case
    responses = run_jobs([(v.spec, v.case) for v in found], cache_dir, workers, scheduler, progress).responses
    sources = [replace(source_from_response(r, v.case), name=v.label) for v, r in zip(found, responses)]
    processed = process_sources(sources, case.agreement.orders, case.simulation.transient_s,
                                slip_jitter=case.operating.slip_jitter)
    reference_index = next((i for i, v in enumerate(found) if v.spec.model != "lumped"), 0)
    reference = processed[reference_index]
    default_lines = processed[0].lines["x"].amplitudes
    rows = []
    for variant, source in zip(found, processed):
        metrics = compare_sources(case.name, reference, source, replace(case.agreement, directions=("x",)))
        signature = max((m.value for m in metrics if m.metric == "signature_difference"), default=0.0)
        dominant = next(m for m in metrics if m.metric == "dominant_order")
        change = 100.0 * (source.lines["x"].amplitudes / default_lines - 1.0)
        rows.append(AssumptionRow(variant, source, change, signature, dominant.value == dominant.reference_value))
    return rows, reference.name


def assumptions_figure(case: Case, rows: Sequence[AssumptionRow]) -> Figure:
    """Lines f_o..3f_o along x of every variant, grouped, on a log scale."""
    figure, axis = plt.subplots(figsize=(12, 4.8), constrained_layout=True)
    orders = rows[0].processed.lines["x"].orders
    width = 0.8 / len(orders)
    positions = np.arange(len(rows))
    for index, order in enumerate(orders):
        values = [row.processed.lines["x"].amplitude(order) for row in rows]
        axis.bar(positions + (index - (len(orders) - 1) / 2) * width, values, width, label=f"{order} f_o")
    axis.set_xticks(positions, [row.variant.label for row in rows], rotation=35, ha="right", fontsize=8)
    axis.set(yscale="log", ylabel="x-acceleration line (m/s²)", title=f"{case.name}: lines under each assumption")
    axis.legend()
    return figure


def write_assumptions_report(case: Case, rows: Sequence[AssumptionRow], reference: str, out_dir: Path) -> list[Path]:
    """assumptions.md / .html / .json and the figure in ``out_dir`` (staged: a failure half-way
    leaves ``out_dir`` as it was)."""
    with report_bundle(out_dir, f"Contact-model assumptions: {case.name}", "assumptions") as bundle:
        document = bundle.document
        document.paragraph(
            f"Each row changes one assumption from the default lumped model (asymptotic law, Hertz 3/2, the case's "
            f"damping, e = 0, no axial load, no clearance). "
            f"Change: relative to the default, per line. Agreement: against the reference '{reference}', "
            "largest normalised-signature difference over the compared lines and whether the dominant order is the same."
        )
        if radial_only(case) != case:
            document.paragraph("The case's axial load and diametral clearance are removed for every row but the "
                               "load-state ones: the 2-DOF default and the multibody model do not carry them.")
        header = ["group", "variant", *[f"{n} f_o (m/s²)" for n in rows[0].processed.lines["x"].orders],
                  "change (%)", "signature diff vs reference", "same dominant"]
        table = []
        for row in rows:
            amplitudes = [f"{a:.4g}" for a in row.processed.lines["x"].amplitudes]
            change = ", ".join(f"{c:+.1f}" for c in row.change_percent)
            table.append([row.variant.group, row.variant.label, *amplitudes, change, f"{row.signature_difference:.3f}",
                          "yes" if row.same_dominant else "no"])
        document.table(header, table)
        bundle.figure(f"{case.name}-assumptions", assumptions_figure(case, rows), "lines under each assumption")
        law_rows = []
        if case.defects and any(row.variant.spec.model != "lumped" for row in rows):  # the laws are the models' own
            from comparisons.studies.contact_laws import CONTACT_LAW_HEADER, contact_law_reference, contact_law_table

            law_rows = contact_law_reference(case)
        if law_rows:
            document.heading("Contact laws against the elastic half-space")
            document.paragraph("Reference curves of the contact-law rows: the half-space edge sweep of `bearing-xcheck contact` "
                               "(the most loaded ball at its static approach across each defect) and, for a through notch, "
                               "the FE walls' (issue 20), each law against each.")
            document.table(CONTACT_LAW_HEADER, contact_law_table(law_rows))
        bundle.summary = {
            "contact_laws": [row.as_record() for row in law_rows],
            "case": case.name,
            "reference": reference,
            "rows": [
                {"group": r.variant.group, "variant": r.variant.label,
                 "amplitude_m_s2": [float(a) for a in r.processed.lines["x"].amplitudes],
                 "change_percent": [float(c) for c in r.change_percent],
                 "signature_difference": r.signature_difference, "same_dominant": r.same_dominant}
                for r in rows
            ],
        }
    return bundle.written

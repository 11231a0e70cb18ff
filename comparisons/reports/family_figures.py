"""The envelope spectrum of each source with its defect's line family marked (issue 19): carriers
m x (f_o, BPFI or 2 BSF) solid, their sidebands k x (f_r or FTF) dashed, every line's height over
the local median written beside it for a measured source (a model's envelope has no noise floor)."""

from __future__ import annotations

from collections.abc import Sequence

from matplotlib.figure import Figure

from comparisons.agreement.families import SourceFamily
from comparisons.reports.figures import figure_grid, peak_preserving_points

LIMIT_OVER_HIGHEST = 1.12  # the spectrum is drawn to 1.12 x the family's highest line
CARRIER_COLOUR, SIDEBAND_COLOUR = "tab:red", "tab:orange"


def family_spectrum_figure(case: str, sources: Sequence[SourceFamily]) -> Figure:
    """One panel per source: its envelope amplitude spectrum (log scale) with the family's lines."""
    figure, axes = figure_grid(len(sources), 1, 11.0, 3.0)
    for axis, source in zip(axes[:, 0], sources):
        family = source.lines.family
        limit_hz = LIMIT_OVER_HIGHEST * max(family.frequencies_hz())
        spectrum = peak_preserving_points(source.spectrum.band(1.0, limit_hz))
        axis.semilogy(spectrum.frequencies_hz, spectrum.amplitudes, lw=0.7, color="0.25")
        for line in family.lines:
            frequency_hz = family.frequency_hz(line)
            carrier = line[1] == 0
            axis.axvline(frequency_hz, color=CARRIER_COLOUR if carrier else SIDEBAND_COLOUR, lw=0.8 if carrier else 0.6,
                         ls="-" if carrier else "--", zorder=0)
            if source.measured:
                axis.annotate(f"{source.lines.height(line):.0f}", (frequency_hz, source.lines.amplitude(line)),
                              fontsize=6, ha="center", va="bottom", xytext=(0, 2), textcoords="offset points")
        label = family.label((1, 0))
        axis.set(xlim=(0.0, limit_hz), xlabel="frequency (Hz)", ylabel="envelope (m/s²)",
                 title=f"{source.name}: {label} = {family.carrier_hz:.2f} Hz"
                       + (" (searched; numbers: height over the local median)" if source.measured else " (kinematic)"))
    carrier = sources[0].lines.family.label((1, 0))
    figure.suptitle(f"{case}: envelope spectra, solid: m x {carrier}, dashed: their sidebands")
    return figure

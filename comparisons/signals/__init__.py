"""Signals: spectra, envelopes and the lines of a model response (below every other sub-package)."""

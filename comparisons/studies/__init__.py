"""Studies: the paper's Section 4 series, the assumptions report and sweeps."""

"""Measured recordings: readers by file kind (a registry), units and the model direction they are compared with."""

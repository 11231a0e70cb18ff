"""Measured recordings: readers by file kind, units and the model direction they are compared with."""

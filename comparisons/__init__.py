"""Application layer: spectral lines, agreement between sources, reports, studies and the CLI.

The top floor of the toolkit: it may import ``cases``, ``lumped``, ``meshes`` and ``multibody``;
nothing imports it.
"""

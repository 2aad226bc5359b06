"""Figures.  Each function takes a result object and ``ax=None`` and returns the figure.

The axes set-up (new figure or given axes, labels, grid), the one style per mode
name and the angle text live in :mod:`rotornet_ctrl.plots._axes`; the results'
``.plot()`` methods are thin calls into these functions.

The physics modules never import this package (nor matplotlib); only the report
and the CLI do.
"""

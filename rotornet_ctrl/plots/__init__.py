"""Figures.  Each function takes a result object and ``ax=None`` and returns the figure.

The physics modules never import this package (nor matplotlib); only the report
and the CLI do.
"""

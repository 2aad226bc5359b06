"""rotornet_ctrl: control design and stability analysis of the Rotornet decelerator.

The Rotornet (NASA CR-247, Kyser 1965) is a large spinning filamentary disk on the
nose of an entry vehicle, stiffened by its spin and cooled by radiation.  The
package is layered, data flowing one way:

numeric models (SI floats: ``net``, ``atmosphere``, ``aerothermal``, ``materials``,
``sizing``, ``entry``, ``dynamics``) -> analyses (``stability``, ``augmentation``)
-> plots, report and command line (``plots``, ``report``, ``cli``).

Importing the package imports none of matplotlib, pint, SymPy or the CLI; import
the submodule you need.
"""

__version__ = "0.1.0"

__all__ = ["__version__"]

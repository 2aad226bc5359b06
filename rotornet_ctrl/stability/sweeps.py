"""Root loci of the Rotornet model against its parameters and the hub-moment gain.

* :func:`parameter_sweep`, :func:`campbell_sweep` - complex-form roots against
  coning, spin, cg height or hub radius, every point rebalanced
  (``FlightCondition.rebalanced``), branches named by shape
  (:mod:`rotornet_ctrl.stability.naming`).
* :func:`hub_moment_locus` - the root locus of a hub *moment* fed back from the
  gyro's attitude (N m/rad); not Fig 38, whose gain |A| is a hub *tilt* per
  attitude error (:func:`rotornet_ctrl.augmentation.maps.tilt_gain_locus`).
* :func:`mode_sweep` - one named mode (the spiral) against a parameter.
"""

import dataclasses
import math

import numpy as np

from rotornet_ctrl import dynamics
from rotornet_ctrl._validate import check_finite, check_positive
from rotornet_ctrl.stability import loci as _loci
from rotornet_ctrl.stability import modes as _modes
from rotornet_ctrl.stability import naming as _naming
from rotornet_ctrl.stability.rotornet import complex_matrix, path_root

__all__ = ["SWEEP_PARAMETERS", "ModeSweep", "conditions_along", "parameter_sweep",
           "campbell_sweep", "hub_moment_locus", "mode_sweep"]


@dataclasses.dataclass(frozen=True)
class ModeSweep:
    """One named mode against a parameter.

    Attributes
    ----------
    mode_name : str
        The mode followed.
    parameter : str
        Parameter swept.
    unit : str
        Unit of ``values`` (report-friendly: deg, rpm, h/R, b/R).
    values : numpy.ndarray
        Parameter values.
    growth_rate_per_s : numpy.ndarray
        ``Re(lambda)`` of the mode (1/s).
    frequency_per_rev : numpy.ndarray
        Signed ``Im(lambda) / omega`` (cycles/rev; + forward whirl).
    nominal_value : float or None
        The nominal parameter value (marked on plots).
    locus : ParameterLocus
        All branches of the sweep.
    """

    mode_name: str
    parameter: str
    unit: str
    values: np.ndarray
    growth_rate_per_s: np.ndarray
    frequency_per_rev: np.ndarray
    nominal_value: float | None
    locus: object

    def plot(self, fig=None):
        """Growth rate of the mode against the parameter (one panel).

        A thin call into :func:`rotornet_ctrl.plots.stability.plot_spiral`
        (matplotlib is imported only now).  Returns the figure.
        """
        from rotornet_ctrl.plots import stability as _plots

        return _plots.plot_spiral([self], fig=fig)


def _namer(omega, mdiag, path):
    names = tuple(dynamics.COMPLEX_COORDINATES)
    fam = _naming.complex_families()

    def namer(w, v):
        recs = [_modes.mode_record(w[k], v[:, k], names, omega, mdiag, complex_form=True,
                                   name=f"mode {k + 1}") for k in range(len(w))]
        return [m.name for m in _naming.name_modes(recs, fam, omega, path_root=path)]

    return namer


#: Sweepable parameters: name -> (unit shown, factor from the shown unit to SI or
#: "R" for a fraction of the net radius, FlightCondition.rebalanced() keyword).
SWEEP_PARAMETERS = {
    "coning": ("deg", math.pi / 180.0, "coning"),
    "spin": ("rpm", 2.0 * math.pi / 60.0, "spin_rate"),
    "cg_height": ("h/R", "R", "cg_height"),
    "hub_radius": ("b/R", "R", "hub_radius"),
}


def conditions_along(base, parameter, values):
    """Rebalanced conditions with one parameter set to ``values`` (shown units).

    Parameters
    ----------
    base : FlightCondition
        Base condition.
    parameter : {"coning", "spin", "cg_height", "hub_radius"}
        Parameter (units deg, rpm, fraction of R, fraction of R).
    values : array_like
        Values in those units.

    Returns
    -------
    FlightCondition
        Batched over ``values``.
    """
    if parameter not in SWEEP_PARAMETERS:
        raise ValueError(f"parameter = {parameter!r} is not one of "
                         f"{', '.join(map(repr, SWEEP_PARAMETERS))}")
    _, factor, key = SWEEP_PARAMETERS[parameter]
    vals = np.asarray(check_finite(parameter, values), float)
    si = vals * (float(base.net_radius) if factor == "R" else factor)
    return base.rebalanced(**{key: si})


def parameter_sweep(base, parameter, values, reference=None):
    """Roots of the complex form against one parameter, branches named by shape.

    Parameters
    ----------
    base : FlightCondition
        Base condition (rebalanced at every value, ``FlightCondition.rebalanced``).
    parameter : {"coning", "spin", "cg_height", "hub_radius"}
        The parameter (deg, rpm, h/R, b/R).
    values : array_like
        Its values, increasing.
    reference : float, optional
        Value at which the branches are named (default: the base condition's
        own value, added to the sweep when it is not among ``values``, so that
        the names are those of the base condition and not of a neighbour that
        may lie across a coalescence).

    Returns
    -------
    ParameterLocus
        ``complex_form=True``; ``spin_rate`` per value.
    """
    vals = np.asarray(values, float)
    if reference is None:
        _, factor, key = SWEEP_PARAMETERS[parameter]
        reference = float(getattr(base, key)) / (float(base.net_radius) if factor == "R"
                                                 else factor)
        if vals.ndim == 1 and not np.any(np.isclose(vals, reference, rtol=1e-12, atol=0.0)):
            vals = np.sort(np.append(vals, reference))
    conds = conditions_along(base, parameter, vals)
    ri = int(np.argmin(np.abs(vals - reference)))
    Ac, mdiag = complex_matrix(conds)
    omega = np.broadcast_to(np.asarray(conds.spin_rate, float), vals.shape)
    prt = np.broadcast_to(path_root(conds), vals.shape)
    namer = _namer(float(omega[ri]), mdiag[ri], float(prt[ri]))
    return _loci.parameter_locus(lambda _: Ac, vals, parameter, SWEEP_PARAMETERS[parameter][0],
                                 spin_rate=omega, namer=namer, reference_index=ri,
                                 complex_form=True)


def campbell_sweep(base, spin_rpm):
    """Campbell sweep: roots against spin rate (rpm) at the base coning angle.

    Returns
    -------
    ParameterLocus
        ``parameter = "spin"``, values in rpm, ``spin_rate`` in rad/s.
    """
    vals = np.asarray(check_positive("spin_rpm", spin_rpm, "rpm"), float)
    return parameter_sweep(base, "spin", vals)


def hub_moment_locus(cond, gains, phase=0.0):
    """Root locus of the gyro-to-hub-moment loop against the moment gain (not Fig 38).

    The loop is ``u = -k R(phase) y``: the hub moments (N m, ``dynamics.INPUTS``)
    fed back from the gyro's payload attitude (rad, ``dynamics.OUTPUTS``) through
    the plane rotation ``R(phase)`` (the complex gain ``k e^{i phase}``).

    Parameters
    ----------
    cond : FlightCondition
        A single flight condition.
    gains : array_like
        Gains ``k`` (N m/rad), starting at 0 for the open-loop poles.
    phase : float, optional
        Phase of the complex gain (rad), positive in the spin direction.

    Returns
    -------
    RootLocus
    """
    sys = dynamics.state_space(cond)
    return _loci.gain_root_locus(sys, gains, _loci.plane_rotation(phase),
                                 inputs=list(dynamics.INPUTS), outputs=list(dynamics.OUTPUTS))


def mode_sweep(base, parameter, values, mode="spiral"):
    """Growth rate and frequency of one named mode against a parameter.

    Parameters
    ----------
    base : FlightCondition
        Base condition (rebalanced at every value).
    parameter : {"coning", "spin", "cg_height", "hub_radius"}
        The parameter (deg, rpm, h/R, b/R).
    values : array_like
        Its values.
    mode : str, optional
        Mode name (named at the value nearest the base, then tracked).

    Returns
    -------
    ModeSweep
    """
    loc = parameter_sweep(base, parameter, values)
    br = loc.branch(mode)
    unit, factor, key = SWEEP_PARAMETERS[parameter]
    nominal = float(getattr(base, key)) / (float(base.net_radius) if factor == "R" else factor)
    return ModeSweep(mode, parameter, unit, loc.values, br.real,
                     br.imag / np.abs(loc.spin_rate), nominal, loc)

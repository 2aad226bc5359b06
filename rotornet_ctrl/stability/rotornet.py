"""The modes of one flight condition of the 8-DOF Rotornet model (CR-247 Section IX).

Built on :mod:`rotornet_ctrl.dynamics` (the linear gyroscopic model: per plane the
payload's lateral translation, the payload's pitch, the hub's tilt relative to the
payload and the net's tilt relative to the hub; two planes coupled by the spin).

* :func:`analyse` - every mode of one flight condition, named by its shape
  (:mod:`rotornet_ctrl.stability.naming`), with the verdict
  (:mod:`rotornet_ctrl.stability.verdict`).
* :func:`complex_matrix`, :func:`path_root` - the complex form with its mass
  diagonal, the path root's expected position.

The sweeps (parameter loci, Campbell, the hub-moment locus, one mode against a
parameter) are in :mod:`rotornet_ctrl.stability.sweeps`, the Fig 37 divergence
boundary in :mod:`rotornet_ctrl.stability.fig37`.
"""

import dataclasses

import numpy as np
from scipy.optimize import linear_sum_assignment

from rotornet_ctrl import dynamics
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.stability import modes as _modes
from rotornet_ctrl.stability import naming as _naming
from rotornet_ctrl.stability import verdict as _verdict

__all__ = ["RotornetModes", "analyse", "complex_matrix", "path_root"]


@dataclasses.dataclass(frozen=True)
class RotornetModes:
    """All modes of one flight condition.

    Attributes
    ----------
    condition : rotornet_ctrl.dynamics.FlightCondition
        The flight condition (scalar fields).
    eigenvalues : numpy.ndarray, shape (16,), complex
        Roots of the real 16-state form (1/s), sorted.
    eigenvalues_complex_form : numpy.ndarray, shape (8,), complex
        Roots of the complex 8-state form (1/s); ``Im > 0`` whirls with the spin.
    modes : tuple of Mode
        One per complex-form root, named by shape.
    spin_rate : float
        Spin rate (rad/s).
    forms_agree : float
        Largest distance (1/s) between the real-form roots and the complex-form
        roots with their conjugates (a consistency check, ~1e-12 relative).
    verdict : rotornet_ctrl.stability.verdict.Verdict
        The verdict of the complex-form roots (the ignorable lateral position's
        exact zero left out, nothing else).
    """

    condition: object
    eigenvalues: np.ndarray
    eigenvalues_complex_form: np.ndarray
    modes: tuple
    spin_rate: float
    forms_agree: float
    verdict: object

    def mode(self, name):
        """Return the mode called ``name``."""
        for m in self.modes:
            if m.name == name:
                return m
        raise ValueError(f"mode = {name!r} is not one of {', '.join(m.name for m in self.modes)}")

    @property
    def vehicle_modes(self):
        """The modes that are modes of the vehicle (not the neutral/path roots)."""
        return tuple(m for m in self.modes if m.name not in _naming.NOT_MODES)

    @property
    def stable(self):
        """The verdict: every root but the structural neutral zero has Re < 0."""
        return self.verdict.stable

    @property
    def unstable(self):
        """The modes of the roots the verdict finds growing (Re >= 0), fastest first.

        Chosen by root, not by label: a growing root named "path (artefact, u
        fixed)" is listed.
        """
        w = np.asarray(self.eigenvalues_complex_form)
        out = []
        for i in self.verdict.unstable:
            k = int(np.argmin([abs(m.eigenvalue - w[i]) for m in self.modes]))
            out.append(self.modes[k])
        return tuple(out)

    def plot(self, ax=None, **kwargs):
        """The roots in the root plane, one marker per named mode.

        A thin call into :mod:`rotornet_ctrl.plots` (matplotlib is imported only
        now); ``ax`` and ``kwargs`` go to plot_modes.  Returns the figure.
        """
        from rotornet_ctrl.plots import stability as _plots

        return _plots.plot_modes(self, ax=ax, **kwargs)



def complex_matrix(cond):
    """Complex 8-state matrix of the model and its mass diagonal (vectorised).

    ``dynamics.complex_form`` (the one complex builder, which carries its mass
    matrix), returned as the pair the mode analysis uses.

    Parameters
    ----------
    cond : rotornet_ctrl.dynamics.FlightCondition
        Flight condition; array fields give a batch.

    Returns
    -------
    A : numpy.ndarray, shape (..., 8, 8), complex
        State matrix over ``dynamics.COMPLEX_STATE_NAMES`` (1/s, 1/s^2 blocks).
    mass_diag : numpy.ndarray, shape (..., 4)
        Diagonal of the complex mass matrix (kg; kg m^2).
    """
    cm = dynamics.complex_form(cond)
    return cm.A, cm.mass_diagonal


def path_root(cond):
    """Return the path-artefact root ``-a_d / u`` (1/s) of a flight condition (vectorised).

    With the flight speed ``u`` held fixed in the linear model, a lateral
    velocity perturbation decays as the deceleration ``a_d = N g`` turns the
    velocity vector: a real root near ``-N g / u`` that is not a vehicle mode.
    """
    return -np.asarray(cond.deceleration, float) / np.asarray(cond.speed, float)


def _scalar(x, name):
    a = np.asarray(x, float)
    if a.ndim:
        raise ValueError(f"{name} has shape {a.shape}; a single flight condition is required")
    return float(a)


def analyse(cond):
    """Every mode of one flight condition, named by its shape: the rigid-cone 8-DOF model.

    This is the report's model (CR-247 Section IX), whatever the package's default
    net model (:data:`rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`, the membrane net,
    which ``rotornet stability`` uses without ``--net-model``): the membrane model of
    the same condition is :func:`rotornet_ctrl.flight_cases.membrane_point`.

    Parameters
    ----------
    cond : rotornet_ctrl.dynamics.FlightCondition
        A single flight condition (SI).

    Returns
    -------
    RotornetModes

    Raises
    ------
    ValueError
        For a batched condition.
    ComputationError
        If the real 16-state and complex 8-state roots disagree by more than
        ``1e-6`` of the largest root (then they are not the same model).
    """
    if cond.shape != ():
        raise ValueError(f"cond has batch shape {cond.shape}; analyse() needs a single flight "
                         "condition (use whirl_growth or parameter_sweep for batches)")
    omega = _scalar(cond.spin_rate, "spin_rate")
    A16, _, _ = dynamics.first_order(cond)
    w16 = _modes.eigenvalues(A16)
    Ac, mdiag = complex_matrix(cond)
    w, v = _modes.eigen(Ac)
    both = np.concatenate([w, w.conj()])
    cost = np.abs(w16[:, None] - both[None, :])
    r, c = linear_sum_assignment(cost)
    agree = float(cost[r, c].max())
    # Eigenvalues of a 16 x 16 matrix with entries spanning ~1e5 are good to
    # ~1e-10 of the largest; 1e-6 flags a genuine mismatch, never roundoff.
    if agree > 1e-6 * float(np.abs(w16).max()):
        raise ComputationError(f"real and complex forms disagree by {agree:.3g} 1/s")
    names = tuple(dynamics.COMPLEX_COORDINATES)
    recs = _modes.modes_from_eigen(w, v, names, omega=omega, mass_diag=mdiag, complex_form=True)
    named = _naming.name_modes(recs, _naming.complex_families(), omega,
                               path_root=float(path_root(cond)))
    order = {n: i for i, n in enumerate(_naming.MODE_NAMES)}
    named.sort(key=lambda m: (order.get(m.name, len(order)), m.frequency_rad_s))
    wc = np.sort_complex(w)
    return RotornetModes(cond, w16, wc, tuple(named), omega, agree,
                         _verdict.verdict(wc, _verdict.ignorable_states(Ac)))

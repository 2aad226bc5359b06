"""The report's three qualitative findings, measured on a plant (CR-247 Section IX).

1. "the tendency to instability could be suppressed by means of an attitude
   reference gyro and an actuator that would tilt the hub relative to the payload
   in a direction displaced 90 deg with respect to the error signal" (Fig 38):
   the phase that stabilises the spiral with the least gain, and that least gain.
2. "an actuator gain that stabilized the spiral mode also tended to destabilize one
   of the higher modes": the branches, stable in the open loop, that the gain
   drives unstable along the locus at that phase, and the gain where each crosses.
3. "alleviated by inserting a parallel spring and damping compliance in series
   with the actuator" (Fig 39): the largest growth rate at a high gain with the
   stiff actuator against the best series compliance of a (k_s, c_s) grid.

:func:`measure_findings` returns the numbers; whether they agree with the report is
for the caller (tests, the report page) to state.
"""

import dataclasses
import math

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl.augmentation.maps import compliance_map, gain_phase_map, tilt_gain_locus

__all__ = ["AugmentationFindings", "measure_findings", "CROSSING_RESOLUTION"]

#: Resolution (rad/rad) of the crossing gains (least stabilising gain, first gain
#: destabilising a higher mode): the map's |A| grid brackets each crossing and a
#: locus refined inside the bracket to this step (the branch followed from |A| = 0
#: through the coarse grid, then finely) locates it, Re interpolated linearly
#: between the last fine step on one side and the first on the other.  1e-4 is
#: ~1 % of the smallest crossing measured (the nutation at 0.0080 at the
#: cr247-fig17 spiral-only point, b/R = 0.15; ~0.006 at the former b/R = 0.075,
#: 2 %); a 101-point grid over 0-0.5 had put that one at 0.0103 (its step, 0.005,
#: the error).
CROSSING_RESOLUTION = 1e-4


@dataclasses.dataclass(frozen=True)
class AugmentationFindings:
    """Measured findings (see the module docstring).

    Attributes
    ----------
    open_loop_spiral : complex
        The spiral root without augmentation (1/s).
    best_phase : float or None
        Phase that stabilises the spiral with the least gain (rad); ``None`` if no
        phase of the grid stabilises it.
    least_stabilising_gain : float or None
        That least |A| (rad/rad).
    stabilising_gain_at_90 : float or None
        Least |A| stabilising the spiral at phi = +90 deg (rad/rad).
    stabilising_gain_at_minus_90 : float or None
        The same at -90 deg.
    destabilised : tuple of (int, str, float)
        (branch, name, first unstable |A|) of the branches the gain drives
        unstable at ``best_phase`` (stiff actuator).
    relief_gain : float or None
        |A| at which the compliance is assessed: 1.5 times the least stabilising
        gain, at least the first destabilising gain, at most the grid's largest.
    stiff_growth_at_relief_gain : float or None
        Largest growth rate there with the stiff actuator (1/s).
    series_growth_at_relief_gain : float or None
        Smallest, over the (k_s, c_s) grid, largest growth rate (1/s).
    relief_ks, relief_cs : float or None
        The compliance achieving it (N m/rad, N m s/rad).
    gain_grid : numpy.ndarray
        The |A| grid searched (rad/rad); the least stabilising gain and the
        destabilising gains are refined inside it to :data:`CROSSING_RESOLUTION`.
    crossing_resolution : float
        That resolution (rad/rad).
    """

    open_loop_spiral: complex
    best_phase: float | None
    least_stabilising_gain: float | None
    stabilising_gain_at_90: float | None
    stabilising_gain_at_minus_90: float | None
    destabilised: tuple
    relief_gain: float | None
    stiff_growth_at_relief_gain: float | None
    series_growth_at_relief_gain: float | None
    relief_ks: float | None
    relief_cs: float | None
    gain_grid: np.ndarray
    crossing_resolution: float = CROSSING_RESOLUTION

    def as_dict(self):
        """JSON-ready dict (angles in degrees)."""
        def deg(x):
            return None if x is None else math.degrees(x)

        return {
            "open_loop_spiral_per_s": [self.open_loop_spiral.real, self.open_loop_spiral.imag],
            "best_phase_deg": deg(self.best_phase),
            "least_stabilising_gain": self.least_stabilising_gain,
            "stabilising_gain_at_90deg": self.stabilising_gain_at_90,
            "stabilising_gain_at_minus_90deg": self.stabilising_gain_at_minus_90,
            "destabilised_modes": [{"branch": b, "name": n, "first_unstable_gain": g}
                                   for b, n, g in self.destabilised],
            "relief_gain": self.relief_gain,
            "stiff_max_growth_at_relief_gain_per_s": self.stiff_growth_at_relief_gain,
            "series_max_growth_at_relief_gain_per_s": self.series_growth_at_relief_gain,
            "relief_ks_N_m_per_rad": self.relief_ks,
            "relief_cs_N_m_s_per_rad": self.relief_cs,
            "crossing_resolution": self.crossing_resolution,
            "gain_grid_step": float(np.max(np.diff(self.gain_grid))) if self.gain_grid.size > 1
            else None,
        }


def _first_stable(gains, growth):
    ok = growth < 0
    return float(gains[np.argmax(ok)]) if ok.any() else None


def _refined_crossing(plant, grid, phase, branch, becomes_unstable, gyro_lag, spiral_index):
    """The |A| (rad/rad) where ``branch`` first crosses Re = 0, to CROSSING_RESOLUTION.

    ``becomes_unstable``: the crossing from Re < 0 to Re > 0 (else the reverse).
    None if it does not cross on ``grid``.
    """
    loc = tilt_gain_locus(plant, grid, phase, gyro_lag=gyro_lag, spiral_index=spiral_index)
    re = loc.roots[:, branch].real
    hit = re > 0 if becomes_unstable else re < 0
    if not hit.any():
        return None
    k = int(np.argmax(hit))
    if k == 0:
        return float(loc.gains[0])
    lo, hi = float(loc.gains[k - 1]), float(loc.gains[k])
    n = max(int(math.ceil((hi - lo) / CROSSING_RESOLUTION)), 1) + 1
    fine = np.concatenate([loc.gains[:k], np.linspace(lo, hi, n)[1:]])
    floc = tilt_gain_locus(plant, fine, phase, gyro_lag=gyro_lag, spiral_index=spiral_index)
    fre = floc.roots[k - 1:, branch].real
    fg = floc.gains[k - 1:]
    fhit = fre > 0 if becomes_unstable else fre < 0
    j = int(np.argmax(fhit))
    if j == 0:
        return float(fg[0])
    # linear interpolation of Re across the last fine step (error << the step)
    r0, r1 = fre[j - 1], fre[j]
    return float(fg[j - 1] + (fg[j] - fg[j - 1]) * (-r0) / (r1 - r0))


def measure_findings(plant, gains, phases, ks_grid, cs_grid, spiral_index=None,
                     branch_names=None, gyro_lag=0.0):
    """Measure the three findings on one plant.

    Parameters
    ----------
    plant : LoopPlant
        One plant.
    gains : array_like
        Increasing |A| grid from 0 (rad/rad).
    phases : array_like
        Phase grid (rad); should contain +-90 deg.
    ks_grid, cs_grid : array_like
        Series compliance grid (N m/rad, N m s/rad) for finding 3.
    spiral_index : int, optional
        Spiral branch (see :func:`~rotornet_ctrl.augmentation.maps.gain_phase_map`).
    branch_names : sequence of str, optional
        Names of the zero-gain branches.
    gyro_lag : float
        Gyro lag (s).

    Returns
    -------
    AugmentationFindings
    """
    g = np.asarray(gains, dtype=float)
    ph = np.asarray(phases, dtype=float)
    v.check_nonnegative("gains", g)
    m = gain_phase_map(plant, g, ph, gyro_lag=gyro_lag, spiral_index=spiral_index)
    si = m.spiral_index
    least = [_first_stable(g, m.spiral_growth[:, j]) for j in range(len(ph))]
    finite = [(x, j) for j, x in enumerate(least) if x is not None]
    if finite:
        gmin, jbest = min(finite)
        # among phases with the same least grid gain, take the one whose spiral
        # decays fastest there
        ties = [j for x, j in finite if x == gmin]
        i = int(np.searchsorted(g, gmin))
        jbest = min(ties, key=lambda j: m.spiral_growth[i, j])
        best_phase = float(ph[jbest])
        # the least gain at that phase to CROSSING_RESOLUTION, not the grid's step
        gmin = _refined_crossing(plant, g, best_phase, si, False, gyro_lag, si)
    else:
        gmin, best_phase = None, None

    def at(phase):
        # the spiral's least stabilising gain at ``phase``, to CROSSING_RESOLUTION
        return _refined_crossing(plant, g, phase, si, False, gyro_lag, si)

    g90 = at(math.pi / 2)
    gm90 = at(-math.pi / 2)
    destab = ()
    relief = (None, None, None, None, None)
    if best_phase is not None:
        loc = tilt_gain_locus(plant, g, best_phase, gyro_lag=gyro_lag, spiral_index=si)
        names = branch_names or [f"branch {j}" for j in range(loc.roots.shape[1])]
        # each crossing to CROSSING_RESOLUTION (the grid's step was the error before)
        destab = tuple((j, names[j], _refined_crossing(plant, g, best_phase, j, True, gyro_lag,
                                                       si))
                       for j in loc.destabilised if j != si)
        if destab:
            # "an actuator gain that stabilized the spiral mode": 1.5 x the least
            # stabilising gain (a gain with some margin on the spiral), at least the
            # gain where the higher mode crossed
            g_rel = min(max(1.5 * gmin, min(x[2] for x in destab)), float(g[-1]))
            cm = compliance_map(plant, ks_grid, cs_grid, g_rel, best_phase, gyro_lag=gyro_lag,
                                spiral_index=si)
            i, j = np.unravel_index(np.argmin(cm.max_growth), cm.max_growth.shape)
            relief = (g_rel, cm.stiff_max_growth, float(cm.max_growth[i, j]),
                      float(cm.ks[i]), float(cm.cs[j]))
    return AugmentationFindings(
        open_loop_spiral=complex(m.open_loop[si]), best_phase=best_phase,
        least_stabilising_gain=gmin, stabilising_gain_at_90=g90,
        stabilising_gain_at_minus_90=gm90, destabilised=destab, relief_gain=relief[0],
        stiff_growth_at_relief_gain=relief[1], series_growth_at_relief_gain=relief[2],
        relief_ks=relief[3], relief_cs=relief[4], gain_grid=g,
    )

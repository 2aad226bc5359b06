"""The flight state along an entry trajectory, as the nonlinear flight model sees it (SI).

The nonlinear model of :mod:`rotornet_ctrl.flight.model` needs, at every instant,
the dynamic pressure and speed of the flow and the spin rate its spin controller
follows.  :class:`FlightSchedule` interpolates them from an entry run
(:class:`rotornet_ctrl.entry.EntryResult`) in time, the way every linear analysis
of the package reads the trajectory: at each sample the coning angle ``beta_b``,
spin rate ``omega`` and speed ``u`` of the trajectory, with the dynamic pressure
re-solved for this model's rigid-generator cone
(:meth:`rotornet_ctrl.dynamics.FlightCondition.from_trajectory_point`), so that a
frozen-time window of the flight and the linear model at that sample are the same
vehicle in the same state.  The trajectory is *interpolated*, not integrated with
the attitude dynamics: integrating the point-mass equations with the rigid cone's
own drag would fly another trajectory (its C_D at the hub coning angle is 0.7-0.8
of the membrane net's, ``derivations/README.md``) than the one the analyses and
the tuning use.  The deceleration is not interpolated: the model computes it from
its own Newtonian drag at every instant (``deceleration=None``).

Interpolation: monotone cubic (PCHIP) in time, so the spin-rate reference has a
continuous derivative for the spin controller's feed-forward.
"""

import dataclasses

import numpy as np
from scipy.interpolate import PchipInterpolator

from rotornet_ctrl import _validate as v
from rotornet_ctrl.constants import G0
from rotornet_ctrl.errors import ComputationError

__all__ = ["FlightSchedule"]


@dataclasses.dataclass(frozen=True, eq=False)
class FlightSchedule:
    """Dynamic pressure, speed, spin rate and coning along a flight, against time.

    Attributes
    ----------
    t : numpy.ndarray
        Sample times (s), increasing (entry time).
    dynamic_pressure : numpy.ndarray
        This model's balancing dynamic pressure at each sample (Pa).
    speed : numpy.ndarray
        Flight speed (m/s).
    spin_rate : numpy.ndarray
        Spin-rate reference (rad/s).
    coning : numpy.ndarray
        Trajectory hub coning angle (rad), the cone the state is balanced at.
    deceleration : numpy.ndarray
        This model's steady deceleration at each sample (m/s^2), for reference.
    conditions : object
        The batched :class:`rotornet_ctrl.dynamics.FlightCondition` of the samples.
    source : str
        Where the samples come from.
    """

    t: np.ndarray
    dynamic_pressure: np.ndarray
    speed: np.ndarray
    spin_rate: np.ndarray
    coning: np.ndarray
    deceleration: np.ndarray
    conditions: object
    source: str = ""

    def __post_init__(self):
        t = np.asarray(self.t, dtype=float)
        if t.ndim != 1 or t.size < 1:
            raise ValueError("t must be a 1-D array with at least one sample (s)")
        if t.size > 1 and np.any(np.diff(t) <= 0):
            raise ValueError("t must increase (s)")
        object.__setattr__(self, "t", t)
        for name in ("dynamic_pressure", "speed", "spin_rate", "coning", "deceleration"):
            arr = np.asarray(getattr(self, name), dtype=float)
            if arr.shape != t.shape or not np.all(np.isfinite(arr)):
                raise ValueError(f"{name} must be finite, one value per sample ({t.size})")
            object.__setattr__(self, name, arr)
        if self.t.size > 1:
            object.__setattr__(self, "_interp", {
                n: PchipInterpolator(self.t, getattr(self, n))
                for n in ("dynamic_pressure", "speed", "spin_rate", "coning")})

    @property
    def frozen(self):
        """True for a single sample held constant in time."""
        return self.t.size == 1

    @property
    def t_start(self):
        """First time (s)."""
        return float(self.t[0])

    @property
    def t_end(self):
        """Last time (s) (``inf`` when frozen)."""
        return float("inf") if self.frozen else float(self.t[-1])

    def at(self, t):
        """Return (dynamic pressure (Pa), speed (m/s), spin rate (rad/s), its rate (rad/s^2),
        coning (rad)) at time t (s)."""
        if self.frozen:
            return (float(self.dynamic_pressure[0]), float(self.speed[0]),
                    float(self.spin_rate[0]), 0.0, float(self.coning[0]))
        if not self.t[0] - 1e-9 <= t <= self.t[-1] + 1e-9:
            raise ComputationError(f"time {t:.6g} s is outside the schedule "
                                   f"[{self.t[0]:.6g}, {self.t[-1]:.6g}] s")
        f = self._interp
        return (float(f["dynamic_pressure"](t)), float(f["speed"](t)),
                float(f["spin_rate"](t)), float(f["spin_rate"].derivative()(t)),
                float(f["coning"](t)))

    @classmethod
    def frozen_at(cls, cond):
        """A schedule holding one balanced flight condition for all time.

        Parameters
        ----------
        cond : rotornet_ctrl.dynamics.FlightCondition
            A scalar, balanced condition (``from_equilibrium`` and friends).
        """
        if cond.shape != ():
            raise ValueError(f"frozen_at needs a single flight condition, got shape {cond.shape}")
        return cls(t=[0.0], dynamic_pressure=[float(cond.dynamic_pressure)],
                   speed=[float(cond.speed)], spin_rate=[float(cond.spin_rate)],
                   coning=[float(cond.coning)], deceleration=[float(cond.deceleration)],
                   conditions=cond, source="frozen condition")

    @classmethod
    def from_entry(cls, result, vehicle, start_g=1.0, t_start=None, t_end=None):
        """Return the schedule of an entry run from where its deceleration reaches ``start_g``.

        Parameters
        ----------
        result : rotornet_ctrl.entry.EntryResult
            The entry run (histories ``t``, ``beta_b``, ``omega``, ``u``, ``deceleration``).
        vehicle : dict
            Vehicle keyword arguments of
            :meth:`rotornet_ctrl.dynamics.FlightCondition.from_trajectory_point`
            (``FlightCondition.vehicle()``).
        start_g : float
            The flight starts at the first sample whose deceleration reaches this (g)
            (below it the cone is nearly flat and the attitude loads negligible; the
            same opening as the analyses' trajectory window).
        t_start, t_end : float, optional
            Limit the flight to [t_start, t_end] (s) instead (within the run).

        Returns
        -------
        FlightSchedule
        """
        from rotornet_ctrl.dynamics import FlightCondition

        t = np.asarray(result.t, dtype=float)
        v.check_positive("start_g", start_g, "g")
        d = np.asarray(result.deceleration, dtype=float) / G0
        if t_start is None:
            if not np.any(d >= start_g):
                raise ComputationError(f"the deceleration never reaches {start_g} g "
                                       f"(peak {d.max():.3g} g)")
            i0 = int(np.argmax(d >= start_g))
        else:
            v.check_range("t_start", t_start, t[0], t[-1], "s")
            i0 = int(np.searchsorted(t, t_start, side="left"))
        i1 = len(t) - 1
        if t_end is not None:
            v.check_range("t_end", t_end, t[i0], t[-1], "s")
            i1 = int(np.searchsorted(t, t_end, side="right")) - 1
        idx = [i for i in range(i0, i1 + 1) if float(result.beta_b[i]) > 0.0]
        if len(idx) < 2:
            raise ComputationError("fewer than two coned samples in the flight window")
        conds = FlightCondition.stack([FlightCondition.from_trajectory_point(result, i, **vehicle)
                                       for i in idx])
        name = getattr(result, "case_name", "entry")
        return cls(t=t[idx], dynamic_pressure=conds.dynamic_pressure, speed=conds.speed,
                   spin_rate=conds.spin_rate, coning=conds.coning,
                   deceleration=conds.deceleration, conditions=conds,
                   source=f"{name}, t = {t[idx[0]]:.1f}-{t[idx[-1]]:.1f} s "
                          f"(from {start_g:g} g), interpolated")

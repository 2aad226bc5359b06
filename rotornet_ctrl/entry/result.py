"""The result of an entry run: time histories, peaks and the termination reason."""

import csv
import dataclasses
import json
import math
from pathlib import Path

import numpy as np

from rotornet_ctrl import constants as c
from rotornet_ctrl import units as un
from rotornet_ctrl._io import atomic_write

__all__ = ["Peak", "EntryResult", "HISTORY_FIELDS"]

#: Time-history fields with their SI unit, in CSV column order.
HISTORY_FIELDS = (
    ("t", "s"), ("h", "m"), ("u", "m/s"), ("theta", "rad"), ("range", "m"),
    ("deceleration", "m/s^2"), ("q", "Pa"), ("temperature", "K"), ("omega", "rad/s"),
    ("beta_b", "rad"), ("drag_coefficient", "-"), ("hub_stress", "Pa"), ("margin", "-"),
    ("ultimate_strength", "Pa"), ("rho", "kg/m^3"), ("torque", "N m"),
)


@dataclasses.dataclass(frozen=True)
class Peak:
    """Conditions at a peak of one history (SI).

    Attributes
    ----------
    quantity : str
        Which history peaks (``"temperature"``, ``"deceleration"``, ``"beta_b"``).
    value : float
        The peak value (unit of that history).
    t, h, u, theta : float
        Time (s), altitude (m), speed (m/s), flight-path angle (rad) at the peak.
    deceleration : float
        Aerodynamic deceleration D/m (m/s^2) there.
    temperature : float
        Rim temperature (K) there.
    beta_b : float
        Hub coning angle (rad) there.
    omega : float
        Spin rate (rad/s) there.
    interior : bool
        True if the peak lies strictly inside the run (not at its first or last
        point, where the history may still have been rising).
    """

    quantity: str
    value: float
    t: float
    h: float
    u: float
    theta: float
    deceleration: float
    temperature: float
    beta_b: float
    omega: float
    interior: bool


@dataclasses.dataclass(frozen=True)
class EntryResult:
    """Time histories and peaks of one entry run (SI inside).

    Attributes
    ----------
    case_name : str
        The case.
    program : str
        Description of the program flown.
    termination : str
        Why the run ended (one of the event reasons, with the condition).
    termination_kind : str
        Short key of the reason: ``"end-speed"``, ``"ground"``, ``"skip-out"``,
        ``"shock-detachment"``, ``"hub-stress-ultimate"``, ``"temperature-limit"``,
        ``"left-model"``, ``"end-time"``.
    t, h, u, theta, range : numpy.ndarray
        Time (s), altitude (m), speed (m/s), flight-path angle (rad), ground range (m).
    deceleration : numpy.ndarray
        Aerodynamic load D/m (m/s^2); in g: divide by g0.
    q : numpy.ndarray
        Dynamic pressure rho u^2/2 (Pa).
    temperature : numpy.ndarray
        Rim temperature, eq (12) (K).
    omega : numpy.ndarray
        Spin rate (rad/s).
    beta_b : numpy.ndarray
        Hub coning angle (rad).
    drag_coefficient : numpy.ndarray
        C_D on pi R^2 (-).
    hub_stress : numpy.ndarray
        Hub fibre stress s_b (Pa).
    margin : numpy.ndarray
        Margin of safety s_ult(tau)/s_b - 1 (-).
    ultimate_strength : numpy.ndarray
        s_ult(tau) (Pa).
    rho : numpy.ndarray
        Density (kg/m^3).
    torque : numpy.ndarray
        Spin torque (N m).
    max_temperature, max_deceleration, max_coning : Peak
        The peaks and the conditions at each.
    """

    case_name: str
    program: str
    termination: str
    termination_kind: str
    t: np.ndarray
    h: np.ndarray
    u: np.ndarray
    theta: np.ndarray
    range: np.ndarray
    deceleration: np.ndarray
    q: np.ndarray
    temperature: np.ndarray
    omega: np.ndarray
    beta_b: np.ndarray
    drag_coefficient: np.ndarray
    hub_stress: np.ndarray
    margin: np.ndarray
    ultimate_strength: np.ndarray
    rho: np.ndarray
    torque: np.ndarray
    max_temperature: Peak
    max_deceleration: Peak
    max_coning: Peak

    def histories(self):
        """Return a dict name -> array of every time history (SI)."""
        return {name: getattr(self, name) for name, _ in HISTORY_FIELDS}

    def angular_momentum(self, inertia_flat, inertia_ratio):
        """H = I (I_c/I)(beta_b) omega (kg m^2/s) along the run.

        Parameters
        ----------
        inertia_flat : float
            I = m_R R^2 / 2 (kg m^2).
        inertia_ratio : callable
            Scalar I_c/I as a function of beta_b (rad).
        """
        return np.array([inertia_flat * inertia_ratio(b) * w
                         for b, w in zip(self.beta_b, self.omega, strict=True)])

    def summary(self):
        """Return the peaks and the termination as a flat dict: SI and report units.

        Keys follow ``<quantity>_<unit>`` (``max_temperature_degF`` beside
        ``max_temperature_K``); the deceleration is the aerodynamic load factor
        D/(m g0) in g, and in m/s^2.
        """
        out = {"case": self.case_name, "program": self.program,
               "termination": self.termination, "termination_kind": self.termination_kind}
        pt, pd, pc = self.max_temperature, self.max_deceleration, self.max_coning

        def add(name, si, si_suffix, rep):
            out[f"{name}_{si_suffix}"] = float(si)
            out[f"{name}_{rep[0]}"] = float(rep[1](si))

        degf = ("degF", un.K_to_degF)
        ft = ("ft", lambda x: x / un.FT)
        fts = ("ft_s", lambda x: x / un.FT)
        gee = ("g", lambda x: x / c.G0)
        deg = ("deg", math.degrees)
        rpm = ("rpm", lambda x: x / un.RPM)
        add("max_temperature", pt.value, "K", degf)
        add("altitude_at_max_temperature", pt.h, "m", ft)
        add("velocity_at_max_temperature", pt.u, "m_s", fts)
        add("deceleration_at_max_temperature", pt.deceleration, "m_s2", gee)
        add("coning_at_max_temperature", pt.beta_b, "rad", deg)
        add("spin_rate_at_max_temperature", pt.omega, "rad_s", rpm)
        out["time_at_max_temperature_s"] = float(pt.t)
        add("max_deceleration", pd.value, "m_s2", gee)
        add("altitude_at_max_deceleration", pd.h, "m", ft)
        add("velocity_at_max_deceleration", pd.u, "m_s", fts)
        add("temperature_at_max_deceleration", pd.temperature, "K", degf)
        out["time_at_max_deceleration_s"] = float(pd.t)
        add("max_coning", pc.value, "rad", deg)
        add("altitude_at_max_coning", pc.h, "m", ft)
        add("velocity_at_max_coning", pc.u, "m_s", fts)
        add("temperature_at_max_coning", pc.temperature, "K", degf)
        out["time_at_max_coning_s"] = float(pc.t)
        out["peaks_interior"] = bool(pt.interior and pd.interior and pc.interior)
        out["final_time_s"] = float(self.t[-1])
        add("final_altitude", self.h[-1], "m", ft)
        add("final_velocity", self.u[-1], "m_s", fts)
        return out

    def to_json(self, path=None):
        """Write (or return, if ``path`` is None) the summary as JSON text."""
        text = json.dumps(self.summary(), indent=2)
        if path is not None:
            with atomic_write(path) as fh:
                fh.write(text + "\n")
        return text

    def to_csv(self, path):
        """Write the time histories as CSV (SI; header ``name [unit]``)."""
        cols = [getattr(self, n) for n, _ in HISTORY_FIELDS]
        with atomic_write(path, newline="") as fh:
            w = csv.writer(fh)
            w.writerow([f"{n} [{unit}]" for n, unit in HISTORY_FIELDS])
            for row in zip(*cols, strict=True):
                w.writerow([f"{x:.10g}" for x in row])
        return Path(path)

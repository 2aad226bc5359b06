"""The result of an entry run: time histories, peaks and the termination reason."""

import csv
import dataclasses
import json
from pathlib import Path

import numpy as np

from rotornet_ctrl import units as un
from rotornet_ctrl._json import dumps, format_number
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

        The one summary of an entry run: ``rotornet simulate --json`` prints it,
        the report and :meth:`to_json` write it.  Keys follow
        ``<quantity>_<unit>`` (``max_temperature_degF`` beside
        ``max_temperature_K``, :func:`rotornet_ctrl.units.both_units`); the
        deceleration is the aerodynamic load factor D/(m g0) in g, and in m/s^2.
        """
        pt, pn, pc = self.max_temperature, self.max_deceleration, self.max_coning
        out = {"case": self.case_name, "program": self.program}
        un.both_units(out, "max_temperature", pt.value, "K", "degF")
        un.both_units(out, "altitude_at_max_temperature", pt.h, "m", "ft")
        un.both_units(out, "velocity_at_max_temperature", pt.u, "m_s", "ft_s")
        un.both_units(out, "deceleration_at_max_temperature", pt.deceleration, "m_s2", "g")
        un.both_units(out, "coning_at_max_temperature", pt.beta_b, "rad", "deg")
        un.both_units(out, "spin_rate_at_max_temperature", pt.omega, "rad_s", "rpm")
        out["time_at_max_temperature_s"] = float(pt.t)
        un.both_units(out, "max_deceleration", pn.value, "m_s2", "g")
        un.both_units(out, "altitude_at_max_deceleration", pn.h, "m", "ft")
        un.both_units(out, "velocity_at_max_deceleration", pn.u, "m_s", "ft_s")
        un.both_units(out, "temperature_at_max_deceleration", pn.temperature, "K", "degF")
        out["time_at_max_deceleration_s"] = float(pn.t)
        un.both_units(out, "max_coning", pc.value, "rad", "deg")
        un.both_units(out, "altitude_at_max_coning", pc.h, "m", "ft")
        un.both_units(out, "temperature_at_max_coning", pc.temperature, "K", "degF")
        out["time_at_max_coning_s"] = float(pc.t)
        out["deceleration_definition"] = "aerodynamic load factor D/m (gravity not included)"
        out["termination"] = self.termination
        out["termination_kind"] = self.termination_kind
        out["final_time_s"] = float(self.t[-1])
        un.both_units(out, "final_altitude", self.h[-1], "m", "ft")
        un.both_units(out, "final_velocity", self.u[-1], "m_s", "ft_s")
        return out

    def to_json(self, path=None):
        """Write (or return, if ``path`` is None) the summary as JSON text.

        The object is :meth:`summary` and, under ``"peaks"``, every field of the
        three :class:`Peak` records (SI), so that :meth:`load` can rebuild the
        result from this file and the CSV of :meth:`to_csv` beside it.  Numbers
        to 10 significant digits (:mod:`rotornet_ctrl._json`).
        """
        obj = self.summary()
        obj["peaks"] = {name: dataclasses.asdict(getattr(self, name)) for name in _PEAKS}
        text = dumps(obj, indent=2)
        if path is not None:
            with atomic_write(path) as fh:
                fh.write(text + "\n")
        return text

    def to_csv(self, path):
        """Write the time histories as CSV (SI; header ``name [unit]``, 10 significant digits)."""
        cols = [getattr(self, n) for n, _ in HISTORY_FIELDS]
        with atomic_write(path, newline="") as fh:
            w = csv.writer(fh)
            w.writerow([f"{n} [{unit}]" for n, unit in HISTORY_FIELDS])
            for row in zip(*cols, strict=True):
                w.writerow([format_number(float(x)) for x in row])
        return Path(path)

    @classmethod
    def load(cls, path):
        """Read a result back from the CSV of :meth:`to_csv` and the JSON of :meth:`to_json`.

        Parameters
        ----------
        path : str or pathlib.Path
            Either file, or their common stem: ``run.csv``, ``run.json`` or
            ``run`` all read ``run.csv`` (histories) and ``run.json`` (case,
            program, termination and peaks), the pair ``rotornet simulate --out``
            writes.

        Returns
        -------
        EntryResult
            Histories and peaks equal to those saved to within the 10
            significant digits written (relative difference <= 5e-10).

        Raises
        ------
        ValueError
            If a file is missing, the CSV header is not that of
            :data:`HISTORY_FIELDS`, a cell is not a finite number, or the JSON
            lacks a key.
        """
        p = Path(path)
        stem = p.with_suffix("") if p.suffix in (".csv", ".json") else p
        csv_path, json_path = stem.with_suffix(".csv"), stem.with_suffix(".json")
        for f in (csv_path, json_path):
            if not f.is_file():
                raise ValueError(f"path = {str(path)!r}: {f} does not exist (EntryResult.load "
                                 "reads the .csv and .json written by to_csv and to_json)")
        with open(csv_path, newline="") as fh:
            rows = list(csv.reader(fh))
        expected = [f"{n} [{unit}]" for n, unit in HISTORY_FIELDS]
        if not rows or rows[0] != expected:
            raise ValueError(f"path = {str(csv_path)!r}: header is not {','.join(expected)}")
        try:
            data = np.array([[float(x) for x in r] for r in rows[1:]], dtype=float)
        except ValueError as err:
            raise ValueError(f"path = {str(csv_path)!r}: a cell is not a number ({err})") from None
        if (data.shape[0] == 0 or data.shape[1] != len(HISTORY_FIELDS)
                or not np.isfinite(data).all()):
            raise ValueError(f"path = {str(csv_path)!r}: needs at least one row of "
                             f"{len(HISTORY_FIELDS)} finite numbers")
        try:
            meta = json.loads(json_path.read_text())
        except json.JSONDecodeError as err:
            raise ValueError(f"path = {str(json_path)!r}: not valid JSON ({err})") from None
        try:
            peaks = {name: Peak(**meta["peaks"][name]) for name in _PEAKS}
            head = {k: meta[k] for k in ("case", "program", "termination", "termination_kind")}
        except (KeyError, TypeError) as err:
            raise ValueError(f"path = {str(json_path)!r}: missing or bad key {err} (needs the "
                             "summary and 'peaks' that to_json writes)") from None
        hist = {name: data[:, i].copy() for i, (name, _) in enumerate(HISTORY_FIELDS)}
        return cls(head["case"], head["program"], head["termination"], head["termination_kind"],
                   **hist, **peaks)

    def plot(self, kind="rotor", ax=None):
        """Figure of the run: ``kind="rotor"`` Fig 17b, ``"motion"`` Fig 17a.

        A thin call into :mod:`rotornet_ctrl.plots.entry` (matplotlib imported
        there, only now).

        Parameters
        ----------
        kind : {"rotor", "motion"}
            Which figure.
        ax : sequence of matplotlib Axes, optional
            Axes to draw into (4 for "rotor", 5 for "motion"); default a new figure.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from rotornet_ctrl.plots import entry as pe

        plots = {"rotor": pe.plot_rotor_response, "motion": pe.plot_vehicle_motion}
        if kind not in plots:
            raise ValueError(f"kind = {kind!r} is not one of 'rotor', 'motion'")
        return plots[kind](self, ax=ax)


#: The peak fields of an EntryResult, in the order of its attributes.
_PEAKS = ("max_temperature", "max_deceleration", "max_coning")

"""The Table 1 comparison: the computer column from a run beside the report's numbers.

CR-247 Table 1 compares the Fig 17 constant-margin trajectory ("computer
trajectory", drag modulated through the coning angle, 1962 atmosphere) with the
idealized exponential-atmosphere solution.  :func:`table1_rows` extracts the same
eight quantities from an :class:`~rotornet_ctrl.entry.result.EntryResult`.
"""

import dataclasses

import numpy as np

from rotornet_ctrl import constants as c
from rotornet_ctrl import units as un

__all__ = ["Table1Row", "TABLE1_REPORT", "table1_rows", "state_at_temperature_after_peak"]

#: CR-247 Table 1 as printed: quantity -> (unit, computer trajectory, idealized solution).
TABLE1_REPORT = {
    "max_temperature": ("degF", 1308.0, 1310.0),
    "velocity_at_max_temperature": ("ft/s", 21500.0, 22000.0),
    "deceleration_at_max_temperature": ("g", 11.9, 12.2),
    "max_deceleration": ("g", 18.7, 18.7),
    "temperature_at_max_deceleration": ("degF", 1065.0, 1120.0),
    "velocity_at_max_deceleration": ("ft/s", 14700.0, 15800.0),
    "velocity_at_1120degF": ("ft/s", 15600.0, 15800.0),
    "deceleration_at_1120degF": ("g", 18.5, 18.7),
}


@dataclasses.dataclass(frozen=True)
class Table1Row:
    """One row of the comparison (report units).

    Attributes
    ----------
    quantity : str
        Row key (see :data:`TABLE1_REPORT`).
    unit : str
        degF, ft/s or g.
    ours : float
        From the run.
    report_computer : float
        Table 1, computer trajectory.
    report_idealized : float
        Table 1, idealized solution.
    """

    quantity: str
    unit: str
    ours: float
    report_computer: float
    report_idealized: float

    @property
    def relative_difference(self):
        """(ours - report computer) / report computer (-)."""
        return (self.ours - self.report_computer) / self.report_computer


def state_at_temperature_after_peak(result, temperature):
    """Speed (m/s) and deceleration (m/s^2) where the temperature falls to ``temperature`` (K).

    The first crossing after the temperature peak, linearly interpolated between
    history points (spacing <= 0.5 s).

    Raises
    ------
    ValueError
        If the temperature never falls to that value after the peak.
    """
    i0 = int(np.argmax(result.temperature))
    temp = result.temperature[i0:]
    below = np.flatnonzero(temp <= temperature)
    if below.size == 0:
        raise ValueError(f"temperature = {temperature:.6g} K is not reached after the peak")
    j = below[0]
    if j == 0:
        return float(result.u[i0]), float(result.deceleration[i0])
    a, b = i0 + j - 1, i0 + j
    w = (result.temperature[a] - temperature) / (result.temperature[a] - result.temperature[b])
    return (float(result.u[a] + w * (result.u[b] - result.u[a])),
            float(result.deceleration[a] + w * (result.deceleration[b] - result.deceleration[a])))


def table1_rows(result):
    """Return the eight Table 1 quantities of ``result`` beside the report's two columns.

    Parameters
    ----------
    result : EntryResult
        Normally the ``cr247-fig17`` constant-margin run.

    Returns
    -------
    list of Table1Row
    """
    pt, pn = result.max_temperature, result.max_deceleration
    u1120, d1120 = state_at_temperature_after_peak(result, un.degF_to_K(1120.0))
    ours = {
        "max_temperature": un.K_to_degF(pt.value),
        "velocity_at_max_temperature": pt.u / un.FT,
        "deceleration_at_max_temperature": pt.deceleration / c.G0,
        "max_deceleration": pn.value / c.G0,
        "temperature_at_max_deceleration": un.K_to_degF(pn.temperature),
        "velocity_at_max_deceleration": pn.u / un.FT,
        "velocity_at_1120degF": u1120 / un.FT,
        "deceleration_at_1120degF": d1120 / c.G0,
    }
    return [Table1Row(k, unit, float(ours[k]), comp, ideal)
            for k, (unit, comp, ideal) in TABLE1_REPORT.items()]

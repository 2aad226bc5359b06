"""Fibre strength versus temperature, working stress and the temperature-weight parameter.

CR-247 Section VIII compares candidate fibres through their short-time ultimate
strength at temperature (Fig 31) and the temperature-weight parameter
``(sigma eps(VF) tau^4)^(2/3) lambda`` (Fig 32), lambda = s / (rho g) being the
specific strength (eq 39).  **The report's own curves are not in its text**: every
table here is an approximation assembled from the sources listed in
``shared/reference/sources.md``, each table with its source and confidence tag:

* **[V]** seen in a public source (named), **[C]** computed and checked,
  **[D]** derived/interpolated here (not checked against an original),
  **[M]** recalled, unverified.

The tables are (temperature, ultimate strength) pairs interpolated with a
monotone cubic (PCHIP), so the strength never rises with temperature between the
table points and reaches exactly zero at the material's zero-strength temperature.
Below the first table point (room temperature) the room-temperature value is
used: fibres are at least as strong cold, so this is conservative, and the
entry problem never goes there.  Above the zero-strength temperature the strength
is undefined and asking for it is an error.

Silica and the glide example.  The report's glide example (Section VII.D: 3.7 %
weight fraction, silica, safety factor 5, 1650-1800 degF) implies a working
stress of about 40 ksi, i.e. about 200 ksi ultimate *at temperature* (sources.md,
[C]): the report's laboratory silica keeps a large part of its pristine strength
at heat.  Our silica curve is therefore anchored at its two ends on public
values (pristine 5.9 GPa at room temperature, [V] Proctor, Whitney & Johnson 1967;
zero strength in the viscous range between the strain point ~1070 degC and the
softening point ~1600 degC, [M]) and passes through 200 ksi at 1725 degF, the
middle of the example's 1650-1800 degF band ([C], from the report itself).  The
glide test then checks the chain (eq 57, eq 38, this curve), not the curve.

Examples
--------
>>> from rotornet_ctrl.units import degF_to_K, KSI
>>> m = get_material("silica")
>>> round(m.ultimate_strength(degF_to_K(1725.0)) / KSI)
200
>>> float(m.ultimate_strength(m.zero_strength_temperature))
0.0
"""

import bisect
import dataclasses
import math

import numpy as np
from scipy.interpolate import PchipInterpolator
from scipy.optimize import minimize_scalar

from rotornet_ctrl import _validate as v
from rotornet_ctrl import constants as c
from rotornet_ctrl import units as u

__all__ = ["Material", "MATERIALS", "get_material"]


@dataclasses.dataclass(frozen=True)
class Material:
    """A structural fibre: density and short-time ultimate strength versus temperature.

    Attributes
    ----------
    name : str
        Key in :data:`MATERIALS` (``"silica"``, ``"e-glass"`` ...).
    density : float
        Fibre density rho_f (kg/m^3).
    zero_strength_temperature : float
        Temperature at which the strength reaches zero (K); the table's last point.
    source : str
        Citation of the table and density, with the sources.md confidence tags.
    table : tuple of (float, float)
        (temperature K, ultimate strength Pa) pairs, temperature increasing,
        strength non-increasing, the last strength 0.
    strength_scale : float
        Factor the strengths of the original table have been multiplied by
        (1 for the tables as shipped; see :meth:`scaled`).
    """

    name: str
    density: float
    zero_strength_temperature: float
    source: str
    table: tuple
    strength_scale: float = 1.0
    _interp: object = dataclasses.field(init=False, repr=False, compare=False)
    _knots: object = dataclasses.field(init=False, repr=False, compare=False)
    _coef: object = dataclasses.field(init=False, repr=False, compare=False)

    def __post_init__(self):
        t = np.array([p[0] for p in self.table], dtype=float)
        s = np.array([p[1] for p in self.table], dtype=float)
        if t.size < 2 or np.any(np.diff(t) <= 0):
            raise ValueError(f"table of {self.name!r}: temperatures must increase")
        if np.any(np.diff(s) > 0) or s[-1] != 0.0 or np.any(s < 0):
            raise ValueError(
                f"table of {self.name!r}: strength must not increase and must end at 0"
            )
        if not math.isclose(t[-1], self.zero_strength_temperature, rel_tol=1e-12):
            raise ValueError(
                f"table of {self.name!r}: last temperature {t[-1]:.6g} K must be the "
                f"zero-strength temperature {self.zero_strength_temperature:.6g} K"
            )
        v.check_positive("density", self.density, "kg/m^3")
        # PCHIP keeps monotone data monotone (Fritsch & Carlson 1980), so no
        # spurious strength bump appears between the table points.
        pchip = PchipInterpolator(t, s, extrapolate=False)
        object.__setattr__(self, "_interp", pchip)
        # the same cubic pieces, as lists, for a fast scalar evaluation
        object.__setattr__(self, "_knots", [float(x) for x in pchip.x])
        object.__setattr__(self, "_coef", [tuple(float(a) for a in col) for col in pchip.c.T])

    @property
    def table_start_temperature(self):
        """First table temperature (K); below it the strength is held at its value."""
        return float(self.table[0][0])

    def _check_temperature(self, temperature):
        return v.check_range(
            f"temperature (for material {self.name!r})",
            temperature,
            0.0,
            self.zero_strength_temperature,
            "K",
        )

    def ultimate_strength(self, temperature):
        """Short-time ultimate tensile strength at temperature.

        Parameters
        ----------
        temperature : float or array_like
            Fibre temperature (K), 0 <= T <= :attr:`zero_strength_temperature`.

        Returns
        -------
        float or numpy.ndarray
            Ultimate strength (Pa); 0 at the zero-strength temperature.

        Raises
        ------
        ValueError
            If a temperature is NaN, negative or above the zero-strength
            temperature (the message gives the material's range).
        """
        scalar = type(temperature) in (float, int)
        if scalar and 0.0 <= temperature < self.zero_strength_temperature:
            x = self._knots
            if temperature <= x[0]:
                return self.table[0][1]
            i = bisect.bisect_right(x, temperature) - 1
            c3, c2, c1, c0 = self._coef[i]
            dt = temperature - x[i]
            return max(((c3 * dt + c2) * dt + c1) * dt + c0, 0.0)
        t = self._check_temperature(temperature)
        tt = np.maximum(np.asarray(t, dtype=float), self.table_start_temperature)
        # exact zero at the end point (PCHIP leaves round-off there)
        s = np.where(tt >= self.zero_strength_temperature, 0.0,
                     np.maximum(self._interp(tt), 0.0))
        return float(s) if np.ndim(s) == 0 else s

    def working_stress(self, temperature, safety_factor=None, margin=None):
        """Allowable working stress s_w(tau) (eq 16).

        Give exactly one of ``safety_factor`` (s_w = s_ult / SF) or ``margin``
        (s_w = s_ult / (1 + M.S.), the form of eq 16).

        Parameters
        ----------
        temperature : float or array_like
            Fibre temperature (K).
        safety_factor : float, optional
            Safety factor SF >= 1 (-).
        margin : float, optional
            Margin of safety M.S. >= 0 (-).

        Returns
        -------
        float or numpy.ndarray
            Working stress (Pa).
        """
        if (type(safety_factor) in (float, int) and margin is None
                and 1.0 <= safety_factor < math.inf):
            return self.ultimate_strength(temperature) / safety_factor
        return self.ultimate_strength(temperature) / _divisor(safety_factor, margin)

    def scaled(self, factor):
        """Return a copy with every strength multiplied by ``factor``.

        Parameters
        ----------
        factor : float
            Strength scale (-), > 0.  The density and temperatures are unchanged.

        Returns
        -------
        Material
            The scaled material; its :attr:`strength_scale` records the product.
        """
        f = v.check_positive("factor", factor)
        table = tuple((t, s * f) for t, s in self.table)
        return dataclasses.replace(self, table=table, strength_scale=self.strength_scale * f)

    def specific_strength(self, temperature, safety_factor=1.0):
        """Specific strength lambda = s / (rho_f g) (eq 39).

        Parameters
        ----------
        temperature : float or array_like
            Fibre temperature (K).
        safety_factor : float, optional
            Divides the ultimate strength (-); 1 gives lambda_ult of Fig 32.

        Returns
        -------
        float or numpy.ndarray
            lambda (m): the length of fibre that its own weight (at g0) stresses to s.
        """
        sf = v.check_range("safety_factor", safety_factor, 1.0, math.inf)
        return self.ultimate_strength(temperature) / sf / (self.density * c.G0)

    def temperature_weight_parameter(self, temperature, eps_vf=1.0, safety_factor=1.0):
        """Temperature-weight parameter (sigma eps(VF) tau^4)^(2/3) lambda (eq 41, Fig 32).

        The rotor weight fraction is inversely proportional to it (eq 41).

        Parameters
        ----------
        temperature : float or array_like
            Fibre temperature tau (K).
        eps_vf : float, optional
            Emissivity times view factor (-); Fig 32 uses 1.
        safety_factor : float, optional
            Divides the strength (-); Fig 32 uses 1 (lambda_ult).

        Returns
        -------
        float or numpy.ndarray
            The parameter in (W/m^2)^(2/3) m.
        """
        e = v.check_positive("eps_vf", eps_vf)
        t = self._check_temperature(temperature)
        q = c.STEFAN_BOLTZMANN * e * np.asarray(t, dtype=float) ** 4
        out = q ** (2.0 / 3.0) * self.specific_strength(t, safety_factor)
        return float(out) if np.ndim(out) == 0 else out

    def optimum_temperature(self, eps_vf=1.0, safety_factor=1.0):
        """Temperature that maximises the temperature-weight parameter (Fig 32).

        The optimum does not depend on ``eps_vf`` or ``safety_factor`` (both
        scale the parameter); they are accepted for symmetry and validated.

        Parameters
        ----------
        eps_vf : float, optional
            Emissivity times view factor (-).
        safety_factor : float, optional
            Safety factor (-).

        Returns
        -------
        float
            Optimum temperature (K).
        """
        v.check_positive("eps_vf", eps_vf)
        v.check_range("safety_factor", safety_factor, 1.0, math.inf)
        lo, hi = self.table_start_temperature, self.zero_strength_temperature
        grid = np.linspace(lo, hi, 401)
        f = self.temperature_weight_parameter(grid, eps_vf, safety_factor)
        i = int(np.argmax(f))
        a, b = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
        res = minimize_scalar(
            lambda t: -self.temperature_weight_parameter(t, eps_vf, safety_factor),
            bounds=(a, b),
            method="bounded",
            options={"xatol": 1e-3},
        )
        return float(res.x)


def _divisor(safety_factor, margin):
    if (safety_factor is None) == (margin is None):
        raise ValueError(
            "give exactly one of safety_factor (s_ult/SF) or margin (s_ult/(1+M.S.)); "
            f"got safety_factor = {safety_factor!r}, margin = {margin!r}"
        )
    if safety_factor is not None:
        return v.check_range("safety_factor", safety_factor, 1.0, math.inf)
    return 1.0 + v.check_range("margin", margin, 0.0, math.inf)


def _table_c_gpa(points):
    return tuple((p[0] + 273.15, p[1] * 1e9) for p in points)


def _table_f_ksi(points):
    return tuple((u.degF_to_K(p[0]), p[1] * u.KSI) for p in points)


def _make(name, density, table, source):
    return Material(name, density, table[-1][0], source, table)


# --- the tables -------------------------------------------------------------------
# Each table: the points' provenance first, then the density's.  Points marked [D]
# are interpolations made here to give the curve a plausible shape between the
# sourced points; they carry no more authority than that.

_SILICA = _make(
    "silica",
    2200.0,
    _table_f_ksi([
        (75.0, 855.0),    # 5.9 GPa, pristine fused-silica fibre [V] Proctor et al. 1967
        (400.0, 697.0),   # [D] points below 1725 degF: d ln(s)/dT rising smoothly
        (800.0, 548.0),   # [D]   from 0.6e-3 to 1.25e-3 per degF (heat-weakening in
        (1000.0, 449.0),  # [D]   air sets in at 500-1000 degC [V]), so that the
        (1200.0, 364.0),  # [D]   temperature-weight parameter has a single flat peak
        (1400.0, 292.0),  # [D]
        (1600.0, 232.0),  # [D]
        (1725.0, 200.0),  # [C] the report's glide example implies ~200 ksi here
        (1800.0, 182.0),  # [D]
        (2000.0, 132.0),  # [D]
        (2200.0, 82.0),   # [D]
        (2400.0, 0.0),    # [D] zero between strain point ~1070 degC and softening ~1600 degC [M]
    ]),
    "Fused silica, laboratory single fibres. Room temperature 5.9 GPa [V] (Proctor, Whitney & "
    "Johnson, Proc. R. Soc. A 1967); 200 ksi at 1725 degF [C] from the report's own glide example "
    "(sources.md); shape between and zero at 2400 degF (1316 degC, between the strain point "
    "~1070 degC and softening ~1600-1670 degC [M]) [D]. Density 2200 kg/m^3 [M] (the report's "
    "eq 49 uses 0.080 lb/in^3 = 2214 kg/m^3). Approximation: CR-247 Fig 31 is not in its text.",
)

_E_GLASS = _make(
    "e-glass",
    2580.0,
    _table_c_gpa([
        (23.0, 3.45),   # pristine [M] AGY "High Strength Glass Fibers", Table 2 / Fig 2
        (371.0, 2.62),  # [M] same source
        (538.0, 1.73),  # [M] same source
        (650.0, 1.00),  # [D]
        (750.0, 0.40),  # [D]
        (830.0, 0.0),   # [D] zero near the softening point 846 degC [V]
    ]),
    "E-glass fibre, pristine. 3.45/2.62/1.73 GPa at 23/371/538 degC [M] (AGY, 'High Strength "
    "Glass Fibers', Table 2/Fig 2); zero at 830 degC, just below the softening point 846 degC "
    "[V], and the points between [D]. Density 2580 kg/m^3 [V]. Approximation: CR-247 Fig 31 is "
    "not in its text.",
)

_S_GLASS = _make(
    "s-glass",
    2480.0,
    _table_c_gpa([
        (23.0, 4.89),   # [M] AGY, same source
        (371.0, 4.45),  # [M]
        (538.0, 2.40),  # [M]
        (700.0, 1.30),  # [D]
        (850.0, 0.60),  # [D]
        (950.0, 0.22),  # [D]
        (1040.0, 0.0),  # [D] zero near the softening point 1056 degC [V]
    ]),
    "S/S-2 glass (S-994) fibre, pristine. 4.89/4.45/2.4 GPa at 23/371/538 degC [M] (AGY, 'High "
    "Strength Glass Fibers'); zero at 1040 degC, just below the softening point 1056 degC [V], "
    "points between [D]. Density 2480 kg/m^3 [V]. Approximation: CR-247 Fig 31 is not in its "
    "text.",
)

# "X-37B glass": no such designation was found (sources.md).  The report says only
# that its strength reaches zero at 1500 degF (Section V, Fig 17).  Model: the
# E-glass curve's shape (strength / room-temperature strength against the fraction
# of the way from room temperature to zero strength) ending at 1500 degF, at the
# room-temperature level of S-glass (a high-strength laboratory glass, as the report
# says its glass data were).  [D] throughout; the entry simulator calibrates the
# strength scale with Material.scaled.
_X37B_ZERO_C = (1500.0 - 32.0) / 1.8


def _x37b_table():
    e = [(23.0, 3.45), (371.0, 2.62), (538.0, 1.73), (650.0, 1.00), (750.0, 0.40), (830.0, 0.0)]
    t0, t1, s0 = e[0][0], e[-1][0], e[0][1]
    pts = []
    for t, s in e:
        frac = (t - t0) / (t1 - t0)
        pts.append((t0 + frac * (_X37B_ZERO_C - t0), 4.89 * s / s0))
    return _table_c_gpa(pts)


_X37B = _make(
    "x37b-glass",
    2500.0,
    _x37b_table(),
    "'X-37B glass' (CR-247 Fig 17/31): no such designation found; the report gives only its "
    "zero-strength temperature, 1500 degF. Modelled [D]: the E-glass curve shape [M] (AGY) "
    "stretched to end at 1500 degF, at S-glass room-temperature strength 4.89 GPa [M]. Density "
    "2500 kg/m^3 [D] (between E- and S-glass). Approximation: CR-247 Fig 31 is not in its text.",
)

_RENE41 = _make(
    "rene41",
    8250.0,
    _table_c_gpa([
        (23.0, 1.42),    # aged [M] (solution-annealed sheet 1.021 GPa [V], Haynes R-41 data)
        (538.0, 1.35),   # [D] flat to ~1000 degF like the Haynes 25 proxy [V]
        (760.0, 1.15),   # [M] ~1.1-1.2 GPa
        (870.0, 0.70),   # [M]
        (980.0, 0.30),   # [M]
        (1093.0, 0.15),  # [D] halves per 200 degF like Hastelloy X / Haynes 25 [V]
        (1204.0, 0.07),  # [D] same proxy
        (1315.0, 0.0),   # [M] melting range of Rene 41 starts near 1315 degC
    ]),
    "Rene 41, aged. 1.42/1.15/0.70/0.30 GPa at 23/760/870/980 degC [M]; room-temperature "
    "solution-annealed 1021 MPa sheet [V] (Haynes R-41 data sheet); above 980 degC the shape of "
    "the Hastelloy X and Haynes 25 tables [V] (Haynes data sheets) [D]; zero at the start of "
    "melting ~1315 degC [M]. Density 8250 kg/m^3 [M]. Approximation: CR-247 Fig 31 is not in "
    "its text.",
)

_HT1 = _make(
    "ht1",
    1380.0,
    _table_c_gpa([
        (23.0, 0.60),   # [M]
        (150.0, 0.48),  # [M] ~0.8x
        (250.0, 0.36),  # [M] ~0.6x
        (300.0, 0.27),  # [M] ~0.45x
        (400.0, 0.0),   # [M] zero near 370-425 degC
    ]),
    "HT-1 (development name of Nomex aramid): 0.60 GPa at room temperature, about 0.8x/0.6x/"
    "0.45x at 150/250/300 degC, zero near 370-425 degC (400 taken) [M]. Density 1380 kg/m^3 "
    "[M]. Approximation: CR-247 Fig 31 is not in its text.",
)

#: The shipped materials, by name.
MATERIALS = {m.name: m for m in (_SILICA, _E_GLASS, _S_GLASS, _X37B, _RENE41, _HT1)}


def get_material(name):
    """Return the named material.

    Parameters
    ----------
    name : str
        One of ``"silica"``, ``"e-glass"``, ``"s-glass"``, ``"x37b-glass"``,
        ``"rene41"``, ``"ht1"`` (case-insensitive).

    Returns
    -------
    Material
        The material with its strength table.

    Raises
    ------
    ValueError
        For an unknown name (the message lists the known ones).

    Examples
    --------
    >>> get_material("Rene41").density
    8250.0
    """
    key = name.strip().lower() if isinstance(name, str) else name
    v.check_choice("material", key, list(MATERIALS))
    return MATERIALS[key]

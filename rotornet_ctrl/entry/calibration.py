"""The one calibrated number: the glass strength scale of the ``cr247-fig17`` case.

The report's X-37B glass curve (Fig 31) is not in its text; the materials module
models it as a glass curve ending at 1500 degF.  The report calls its 60 lb rotor
"just barely safe" in the constant-margin trajectory, whose coning peaks at
33 deg (Section V, Fig 17).  :func:`calibrate_strength_scale` finds the factor on
the tabulated ultimate strength (at the case's margin of safety; only
scale/(1 + M.S.) matters for the constant-margin trajectory) that makes the
constant-margin coning peak equal to a target, by bracketing and Brent's method
on the peak as a function of log(scale).  Everything else in the Fig 17 / Table 1
comparison is then prediction.

Run ``python -m rotornet_ctrl.entry.calibration`` to recompute the number written
in ``rotornet_ctrl/cases/cr247-fig17.toml``: 0.578977 with the report's hub ring
b/R = 0.15 (the net table's C_D, B, R_c and I_c depend on it; the case file carries
0.5790, rounded up); it was 0.573265 with the former b/R = 0.075.
"""

import dataclasses
import math

from scipy.optimize import brentq

from rotornet_ctrl.errors import ComputationError

__all__ = ["coning_peak", "calibrate_strength_scale"]


def coning_peak(case, strength_scale):
    """Constant-margin coning peak (rad) of ``case`` with the rotor's strength scale replaced.

    Parameters
    ----------
    case : EntryCase
        The case.
    strength_scale : float
        Factor on the material's tabulated ultimate strength (-).

    Returns
    -------
    float
        Peak hub coning angle (rad).  A run that ends early at the net table's
        limit or the shock-detachment event returns its largest coning angle.
    """
    from rotornet_ctrl.entry.runner import simulate

    rotor = dataclasses.replace(case.rotor, strength_scale=float(strength_scale))
    # The shock-detachment event must not stop the calibration runs: lift it to 50 deg.
    c2 = dataclasses.replace(case, rotor=rotor, max_coning=math.radians(50.0))
    return simulate(c2, "constant-margin").max_coning.value


_TARGET = math.radians(33.0)


def calibrate_strength_scale(case, target=_TARGET, bracket=(0.05, 5.0), xtol=1e-6):
    """Strength scale (-) that makes the constant-margin coning peak equal ``target`` (rad).

    Parameters
    ----------
    case : EntryCase
        The case (normally ``load_case("cr247-fig17")``).
    target : float, optional
        Target coning peak (rad); default 33 deg (Fig 17).
    bracket : tuple of float, optional
        Search range of the scale (-).
    xtol : float, optional
        Tolerance on log(scale).

    Returns
    -------
    float
        The scale.

    Raises
    ------
    ComputationError
        If the target is not bracketed.
    """
    def f(log_s):
        return coning_peak(case, math.exp(log_s)) - target

    a, b = math.log(bracket[0]), math.log(bracket[1])
    fa, fb = f(a), f(b)
    if fa * fb > 0:
        raise ComputationError(
            f"coning peak {math.degrees(target):.2f} deg not bracketed by strength scales "
            f"{bracket}: peaks {math.degrees(fa + target):.2f} and "
            f"{math.degrees(fb + target):.2f} deg")
    return math.exp(brentq(f, a, b, xtol=xtol))


def main():  # pragma: no cover - a script entry point, exercised by the test via the function
    """Print the calibrated scale for ``cr247-fig17``."""
    from rotornet_ctrl.entry.case import load_case

    case = load_case("cr247-fig17")
    s = calibrate_strength_scale(case)
    print(f"strength_scale = {s:.6f}  (coning peak {math.degrees(coning_peak(case, s)):.4f} deg)")


if __name__ == "__main__":  # pragma: no cover
    main()

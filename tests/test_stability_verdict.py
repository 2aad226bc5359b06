"""The one verdict rule against an independent count from python-control's poles.

Regression (issue 9): ``rotornet stability default --gains reports/augmentation_gains.toml``
said ``closed_loop_stable: true`` while a root at +0.020 +- 12.7j 1/s grows, because the
namer called it "path (artefact, u fixed)" and artefact names were left out.  The oracle
here is computed from ``augmented_state_space(...).poles()`` / ``state_space(...).poles()``
alone: drop the roots with |p| <= 1e-9 max |p| (the exact zeros of the ignorable lateral
position; nothing else is that small, see verdict.NEUTRAL_RTOL) and require Re < 0 of
the rest.  No numbers of the model are asserted, so nothing here depends on b/R.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from rotornet_ctrl import dynamics
from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.augmentation.gains_file import read_gains
from rotornet_ctrl.augmentation.loop import AugmentationGains
from rotornet_ctrl.augmentation.tuning import gains_at
from rotornet_ctrl.cli import main
from rotornet_ctrl.stability import rotornet as rn
from rotornet_ctrl.stability import verdict as vd

GAINS_FILE = Path(__file__).resolve().parents[1] / "reports" / "augmentation_gains.toml"


def _oracle(poles):
    p = np.asarray(poles, complex)
    live = np.abs(p) > 1e-9 * np.abs(p).max()
    return bool(np.all(p[live].real < 0)), float(p[live].real.max())


def _conditions():
    base = dynamics.FlightCondition.report_default()
    return {
        "default": base,
        "low-coning cg on hub": base.rebalanced(coning=math.radians(10.0), cg_height=0.0),
        "past Fig 37 (h = 1 m)": base.rebalanced(cg_height=1.0),
        "flap tilt": dynamics.FlightCondition.report_default(net_tilt="flap"),
    }


GAINS = {
    "file": read_gains(GAINS_FILE),
    "stiff -90": AugmentationGains(0.062, math.radians(-90.0)),
    "series": AugmentationGains(1.0, math.radians(-30.0), 3.0e5, 3.0e3),
}


@pytest.mark.parametrize("name", list(_conditions()))
def test_open_loop_verdict_equals_poles(name):
    cond = _conditions()[name]
    stable, gmax = _oracle(dynamics.state_space(cond).poles())
    res = rn.analyse(cond)
    assert res.stable == stable
    assert res.verdict.max_growth_rate_per_s == pytest.approx(gmax, rel=1e-6, abs=1e-9)
    # every growing root is named among the unstable modes, whatever its label
    n_growing = sum(1 for z in res.eigenvalues_complex_form if z.real >= 0 and abs(z) > 1e-9 *
                    np.abs(res.eigenvalues_complex_form).max())
    assert len(res.unstable) == n_growing


@pytest.mark.parametrize("gname", list(GAINS))
@pytest.mark.parametrize("name", ["default", "low-coning cg on hub", "flap tilt"])
def test_closed_loop_verdict_equals_poles(name, gname):
    cond = _conditions()[name]
    g = gains_at(GAINS[gname], cond)  # the file may hold a schedule: its gains here
    stable, gmax = _oracle(ap.augmented_state_space(cond, g, net_model="rigid").poles())
    cl = ap.closed_loop_modes(cond, g, net_model="rigid")
    assert cl.stable == stable
    # the tracked roots reach the matrix's roots to ~1e-10 of the largest
    assert cl.max_growth_rate == pytest.approx(gmax, abs=1e-6 * np.abs(cl.eigenvalues).max())


def test_reports_gains_file_default_is_unstable_by_its_poles(capsys):
    """The committed gains at the default: the oracle decides, the CLI must agree."""
    cond = dynamics.FlightCondition.report_default()
    g = gains_at(read_gains(GAINS_FILE), cond)  # as the CLI reads a schedule
    stable, _ = _oracle(ap.augmented_state_space(cond, g, net_model="rigid").poles())
    assert main(["stability", "--net-model", "rigid",
                 "default", "--gains", str(GAINS_FILE), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["closed_loop_stable"] is stable
    assert (out["unstable_modes"] == []) is stable
    assert main(["augment", "--net-model", "rigid",
                 "default", "--gains", str(GAINS_FILE), "--json"]) == 0
    aug = json.loads(capsys.readouterr().out)
    assert aug["stable"] is stable


def test_growing_root_is_never_an_artefact():
    # a growing real root near the path root's position, and a growing whirl
    v = vd.verdict([0.0, 0.02 + 12.7j, 0.02 - 12.7j, -1.0], n_neutral=1)
    assert not v.stable and set(v.unstable) == {1, 2}
    # the structural zero must be (numerically) zero to be left out
    with pytest.raises(Exception, match="structural neutral"):
        vd.verdict([1e-3, -1.0 + 1e3j], n_neutral=1)
    assert vd.verdict([1e-14, -1.0 + 1e3j], n_neutral=1).stable
    assert not vd.verdict([1e-14, -1.0 + 1e3j], n_neutral=0).stable


def test_one_non_oscillating_rule_open_and_closed_loop():
    """The open-loop namer and the closed-loop analysis share one threshold
    (naming.NON_OSCILLATING_RATIO; they had 0.25 and 0.1).  With the series actuator at
    zero gain and k_s, c_s equal to the vehicle's own hub spring and damper the loop is
    the open loop, so every root must get the same whirl label both ways."""
    from rotornet_ctrl.augmentation.analysis import closed_loop_analysis
    from rotornet_ctrl.stability import naming

    for cond in _conditions().values():
        g = AugmentationGains(0.0, 0.0, float(cond.hub_stiffness), float(cond.hub_damping))
        cl = closed_loop_analysis(cond, g, net_model="rigid")["modes"]
        ol = [m for m in rn.analyse(cond).modes if m.name != naming.NEUTRAL]
        for m in ol:
            k = int(np.argmin([abs(c.eigenvalue - m.eigenvalue) for c in cl]))
            assert abs(cl[k].eigenvalue - m.eigenvalue) < 1e-8 * abs(m.eigenvalue) + 1e-12
            assert (cl[k].whirl == "real") == (m.whirl == "real") == bool(
                naming.non_oscillating(m.eigenvalue)), m.name

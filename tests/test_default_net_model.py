"""The package's default net model: decided once, the same for every command and the API.

``rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`` is the membrane net (issue 13: its
checks pass, ``tests/test_membrane*.py``); the rigid cone stays ``--net-model rigid``.
These tests check that the default path *is* the explicit membrane path (the same
matrices, the same roots, to the bit: one code path, nothing recomputed differently),
and that the verdict of a default command is the verdict of its own roots.
"""

import argparse
import json

import numpy as np
import pytest

from rotornet_ctrl import flight_cases
from rotornet_ctrl.augmentation import DEFAULT_NET_MODEL, NET_MODELS, resolve_net_model
from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.cli import _case_options as co
from rotornet_ctrl.cli import main

CASE = "cr247-fig17"


def test_none_is_the_default_and_bad_names_are_refused():
    assert DEFAULT_NET_MODEL in NET_MODELS
    assert resolve_net_model(None) == DEFAULT_NET_MODEL
    for m in NET_MODELS:
        assert resolve_net_model(m) == m
    with pytest.raises(ValueError, match="net_model"):
        resolve_net_model("flexible")
    # the CLI resolves an absent --net-model in the same place: the package default for
    # the commands that have both models, the rigid cone for those that fly only it
    for cmd in co.MEMBRANE_COMMANDS:
        assert co.net_model(argparse.Namespace(command=cmd, net_model=None)) == DEFAULT_NET_MODEL
    assert co.net_model(argparse.Namespace(command="fly", net_model=None)) == "rigid"


def test_default_cli_and_api_are_the_membrane_model(capsys):
    # cr247-fig17 at its peak deceleration; one membrane build, cached in the process
    assert DEFAULT_NET_MODEL == "membrane"
    cond, src = flight_cases.case_condition(CASE)
    p_default, p_membrane = ap.loop_plant(cond), ap.loop_plant(cond, "membrane")
    assert p_default.net_model == "membrane"
    assert np.array_equal(p_default.F0, p_membrane.F0)
    assert np.array_equal(p_default.b, p_membrane.b)

    assert main(["stability", CASE, "--json"]) in (0, 3)
    d = json.loads(capsys.readouterr().out)
    assert main(["stability", CASE, "--net-model", "membrane", "--json"]) in (0, 3)
    e = json.loads(capsys.readouterr().out)
    assert d["net_model"] == "membrane" and d["eigenvalues_complex_form"] == \
        e["eigenvalues_complex_form"]
    # the verdict from the roots (stability.verdict: every root but the ignorable
    # lateral position's exact zero has Re < 0), recomputed from the printed roots
    w = np.array([complex(*z) for z in d["eigenvalues_complex_form"]])
    w = w[np.abs(w) > 0.0]
    assert d["stable"] == bool(np.all(w.real < 0.0))
    # the model's finding with the net's structural damping zeta_s = 0.005: the forward
    # nutation grows (the dual-spin energy sink, tests/test_membrane_damping.py)
    assert not d["stable"] and "nutation" in d["unstable_modes"]
    # the first text line names the model used
    assert main(["stability", CASE]) == 0
    assert capsys.readouterr().out.splitlines()[0].startswith("Rotornet modes, membrane-net model")


def test_default_spiral_point_is_the_reports_and_says_who_analyses_it():
    # the point is the rigid cone's spiral-only point whatever the model
    # (tests/test_verification_membrane.py); the source names the default analyser
    cond, src = flight_cases.case_condition(CASE, at="spiral")
    ref, _ = flight_cases.case_condition(CASE, at="spiral", net_model="rigid")
    assert float(cond.coning) == float(ref.coning)
    assert src.point == ("the report's spiral-only point (rigid-cone model), analysed with "
                         "the membrane net")


def test_membrane_condition_set_states_the_deceleration_it_analyses():
    # The membrane model analyses each condition at its own coned equilibrium, which is
    # the trajectory's (issue 13: within 1 %); the rigid cone needs about twice the
    # loading at the same hub angle.  A condition set's details (the tune JSON's
    # worst_condition) must state the deceleration the model analysed, not the rigid
    # cone's: membrane within 1 % of the trajectory's, rigid well above it.
    mem = ap.condition_set(CASE, n_points=4, net_model="membrane")
    rig = ap.condition_set(CASE, n_points=4, net_model="rigid")
    for dm, dr in zip(mem.details, rig.details, strict=True):
        assert dm["trajectory_deceleration_g"] == dr["trajectory_deceleration_g"]
        assert dm["deceleration_g"] == pytest.approx(dm["trajectory_deceleration_g"], rel=0.01)
        assert dm["dynamic_pressure_Pa"] == pytest.approx(
            dm["trajectory_dynamic_pressure_Pa"], rel=0.01)
        assert dr["deceleration_g"] > 1.3 * dr["trajectory_deceleration_g"]

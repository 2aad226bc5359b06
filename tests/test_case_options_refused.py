"""Trajectory options with CASE 'default' are refused, never silently ignored (issue 15).

Before: ``stability default --at 50``, ``augment default --at spiral``, ``tune default
--points 5`` and ``stability default --program spin-decay`` exited 0 with the same answer
as without the option (one fixed condition has no trajectory to pick a point from).
"""

import pytest

from rotornet_ctrl import flight_cases
from rotornet_ctrl.cli import main


@pytest.mark.parametrize("argv, flag", [
    (["stability", "default", "--at", "50"], "--at"),
    (["augment", "default", "--at", "spiral", "--gain", "0.1", "--phase", "-90"], "--at"),
    (["augment-map", "default", "--at", "spiral"], "--at"),
    (["boundary", "default", "--at", "60", "--quick"], "--at"),
    (["tune", "default", "--points", "5"], "--points"),
    (["stability", "default", "--program", "spin-decay"], "--program"),
])
def test_trajectory_options_with_default_exit_2(capsys, argv, flag):
    code = main(argv)
    out, err = capsys.readouterr()
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and flag in lines[0] and "'default'" in lines[0]


def test_the_service_refuses_them_and_an_entry_case_takes_them():
    with pytest.raises(ValueError, match="--at"):
        flight_cases.case_condition("default", at="spiral")
    with pytest.raises(ValueError, match="--points"):
        flight_cases.case_condition_set("default", n_points=3)
    # the same options on an entry case choose the point (a different condition)
    a, _ = flight_cases.case_condition("cr247-fig17")
    b, _ = flight_cases.case_condition("cr247-fig17", at=60.0)
    assert float(a.coning) != float(b.coning)
    assert flight_cases.case_condition_set("cr247-fig17", n_points=3).condition.shape == (3,)

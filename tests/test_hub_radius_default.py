"""b/R = 0.15 is the default hub radius of every command and of the API (issue 9).

CR-247 Section II: the clamp ring has "a diameter of perhaps fifteen percent of the disk
diameter"; Section X: "about fifteen percent of the rotor diameter".  The radius ratio
equals the diameter ratio, so b/R = 0.15.  Each command that reports a hub radius is
asked for its default; the rest take theirs from the same sources checked here (the net
design, the report vehicle, the case files, the case service).
"""

import json

import pytest

from rotornet_ctrl import flight_cases
from rotornet_ctrl.cli import main
from rotornet_ctrl.dynamics import REPORT_VEHICLE, FlightCondition
from rotornet_ctrl.entry import list_cases, load_case
from rotornet_ctrl.entry.rotor import RotorModel
from rotornet_ctrl.net import STANDARD_NET

REPORT_B_OVER_R = 0.15


def _json(capsys, *argv):
    code = main([*argv, "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    return json.loads(out)


def _hub_values(obj):
    """Every value of a key named ``hub_radius_over_R`` anywhere in a JSON object."""
    if isinstance(obj, dict):
        for k, x in obj.items():
            if k == "hub_radius_over_R":
                yield x
            yield from _hub_values(x)
    elif isinstance(obj, list):
        for x in obj:
            yield from _hub_values(x)


@pytest.mark.parametrize("argv", [
    ("net", "--loading", "0.2"),
    ("modes",),
    ("stability", "default"),
    ("augment", "default", "--gain", "0.05", "--phase", "-90"),
    ("stability", "cr247-fig17"),
])
def test_commands_report_the_report_hub_radius(capsys, argv):
    vals = list(_hub_values(_json(capsys, *argv)))
    assert vals and all(v == pytest.approx(REPORT_B_OVER_R, rel=1e-12) for v in vals)


def test_the_sources_every_command_reads_agree():
    assert STANDARD_NET.hub_radius_over_R == REPORT_B_OVER_R
    assert REPORT_VEHICLE["hub_radius_over_R"] == REPORT_B_OVER_R
    c = FlightCondition.report_default()
    assert float(c.hub_radius / c.net_radius) == pytest.approx(REPORT_B_OVER_R, rel=1e-12)
    for name, _ in list_cases():
        case = load_case(name)
        # the table the simulator flies (a case without the key takes the standard net's)
        assert RotorModel(case.rotor).table.design.hub_radius_over_R == REPORT_B_OVER_R, name
        veh, _ = flight_cases.case_vehicle(name)
        assert float(veh.hub_radius / veh.net_radius) == pytest.approx(REPORT_B_OVER_R,
                                                                       rel=1e-12), name

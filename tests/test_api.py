"""The Python API: saved entry results load back, results plot, one number policy.

Round trips are checked against the 10 significant digits the files carry
(:mod:`rotornet_ctrl._json`): a value read back is within 5e-10 relative of the
one written (half a unit in the 10th digit), and writing what was read gives
byte-identical files (the policy is idempotent).
"""

import json
import math

import numpy as np
import pytest

import rotornet_ctrl as rc
from rotornet_ctrl import _json
from rotornet_ctrl.entry.result import HISTORY_FIELDS

#: Relative error of a number written to 10 significant digits: half a unit of the 10th.
ROUND_TRIP_RTOL = 5e-10


@pytest.fixture(scope="module")
def table1_run():
    return rc.simulate(rc.load_case("cr247-table1"))


def test_entry_result_loads_back_from_its_csv_and_json(tmp_path, table1_run):
    res = table1_run
    res.to_csv(tmp_path / "run.csv")
    res.to_json(tmp_path / "run.json")
    for path in ("run", "run.csv", "run.json"):
        back = rc.EntryResult.load(tmp_path / path)
        for name, _ in HISTORY_FIELDS:
            np.testing.assert_allclose(getattr(back, name), getattr(res, name),
                                       rtol=ROUND_TRIP_RTOL, atol=0.0, err_msg=name)
        for peak in ("max_temperature", "max_deceleration", "max_coning"):
            a, b = getattr(res, peak), getattr(back, peak)
            assert (a.quantity, a.interior) == (b.quantity, b.interior)
            for f in ("value", "t", "h", "u", "theta", "deceleration", "temperature", "beta_b",
                      "omega"):
                assert getattr(b, f) == pytest.approx(getattr(a, f), rel=ROUND_TRIP_RTOL,
                                                      abs=0.0), (peak, f)
        assert (back.case_name, back.program, back.termination, back.termination_kind) == (
            res.case_name, res.program, res.termination, res.termination_kind)
    # what was read, written again: the same CSV bytes and the same peaks; the report-unit
    # keys of the summary are converted from the rounded SI values and rounded again, so
    # they agree to two roundings (1e-9 relative), not to the bit
    back.to_csv(tmp_path / "again.csv")
    back.to_json(tmp_path / "again.json")
    assert (tmp_path / "again.csv").read_bytes() == (tmp_path / "run.csv").read_bytes()
    first, again = (json.loads((tmp_path / f).read_text()) for f in ("run.json", "again.json"))
    assert again["peaks"] == first["peaks"]
    assert list(again) == list(first)
    for k, v in first.items():
        if isinstance(v, float):
            assert again[k] == pytest.approx(v, rel=2 * ROUND_TRIP_RTOL, abs=0.0), k


def test_cli_out_folder_loads_back(tmp_path, capsys):
    from rotornet_ctrl.cli import main

    assert main(["simulate", "cr247-table1", "--out", str(tmp_path), "--quiet"]) == 0
    printed = capsys.readouterr().out
    back = rc.EntryResult.load(tmp_path / "cr247-table1_constant-cd.csv")
    # the summary of the loaded result prints the same peaks the command printed
    assert f"{back.summary()['max_temperature_degF']:8.0f} degF" in printed
    assert f"{back.summary()['max_deceleration_g']:8.1f} g" in printed


def test_load_refuses_missing_and_bad_files(tmp_path, table1_run):
    with pytest.raises(ValueError, match="does not exist"):
        rc.EntryResult.load(tmp_path / "nothing")
    table1_run.to_csv(tmp_path / "r.csv")
    table1_run.to_json(tmp_path / "r.json")
    text = (tmp_path / "r.csv").read_text().replace("t [s]", "time [s]", 1)
    (tmp_path / "r.csv").write_text(text)
    with pytest.raises(ValueError, match="header"):
        rc.EntryResult.load(tmp_path / "r.csv")
    table1_run.to_csv(tmp_path / "r.csv")
    meta = json.loads((tmp_path / "r.json").read_text())
    del meta["peaks"]
    (tmp_path / "r.json").write_text(json.dumps(meta))
    with pytest.raises(ValueError, match="peaks"):
        rc.EntryResult.load(tmp_path / "r")


def test_simulate_json_is_the_result_summary(capsys, table1_run):
    # One summary: `rotornet simulate --json` prints EntryResult.summary() under the policy.
    from rotornet_ctrl.cli import main

    assert main(["simulate", "cr247-table1", "--json", "--quiet"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out == _json.jsonable(table1_run.summary())
    assert list(out) == list(table1_run.summary())
    assert out["deceleration_definition"].startswith("aerodynamic load factor")


def test_number_policy_rounds_and_states_its_nonfinite_rule():
    assert _json.round_number(1.0 / 3.0) == 0.3333333333
    assert _json.round_number(123456789012.0) == 123456789000.0
    assert math.copysign(1.0, _json.round_number(-1e-300 * 1e-300)) == 1.0   # -0 -> 0
    assert _json.format_number(-0.0) == "0"
    assert _json.format_number("x") == "x" and _json.format_number(3) == 3
    with pytest.raises(ValueError, match="non-finite"):
        _json.jsonable({"a": [1.0, float("nan")]})
    with pytest.raises(ValueError, match="non-finite"):
        _json.dumps(np.array([np.inf]))
    assert _json.jsonable({"a": (np.nan, -np.inf, 2)}, nonfinite="null") == {"a": [None, None, 2]}
    with pytest.raises(ValueError, match="nonfinite"):
        _json.jsonable(1.0, nonfinite="zero")
    # two numbers that differ in the last bits write the same text
    x = 0.1 + 0.2
    assert _json.dumps([x]) == _json.dumps([x * (1 + 4e-16)])


def test_report_csv_writer_uses_the_policy(tmp_path):
    from rotornet_ctrl.report import write_csv

    p = write_csv(tmp_path / "a.csv", ["x", "name", "n"], [[np.float64(2.0) / 3.0, "s", 4],
                                                           [-0.0, "t", np.int64(5)]])
    assert p.read_text().splitlines() == ["x,name,n", "0.6666666667,s,4", "0,t,5"]


def test_saved_figure_has_no_software_metadata(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from PIL import Image

    from rotornet_ctrl.report import save_figure

    paths = []
    for name in ("a.png", "b.png"):
        fig, ax = plt.subplots()
        ax.plot([0, 1], [0, 1])
        paths.append(save_figure(fig, tmp_path / name))
    assert paths[0].read_bytes() == paths[1].read_bytes()
    assert "Software" not in Image.open(paths[0]).info
    fig, ax = plt.subplots()
    ax.plot([0, 1], [1, 0])
    svg = save_figure(fig, tmp_path / "c.svg").read_text()
    assert "<dc:date>" not in svg


def test_results_plot_in_python_control_style():
    # .plot() takes ax=None and returns the figure it drew into (given axes or new).
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cond = rc.FlightCondition.report_default()
    modes = rc.modes(cond)
    fig, ax = plt.subplots()
    assert modes.plot(ax=ax) is fig
    # one legend entry per plotted mode, each carrying its growth rate
    labels = ax.get_legend_handles_labels()[1]
    assert len(labels) == len(modes.modes)
    assert all(label.endswith("1/s") for label in labels)
    rl = rc.hub_moment_locus(cond, np.linspace(0.0, 2e5, 5), math.radians(-90.0))
    f2 = rl.plot()
    assert f2.axes and f2.axes[0].get_legend() is not None
    from rotornet_ctrl.stability import sweeps

    sw = sweeps.mode_sweep(cond, "coning", np.linspace(10.0, 30.0, 5), "spiral")
    assert len(sw.plot().axes) == 1
    pl = rc.parameter_sweep(cond, "coning", np.linspace(10.0, 30.0, 5))
    f3 = pl.plot()
    assert {t.get_text() for t in f3.axes[0].get_legend().get_texts()} == set(pl.names)
    plt.close("all")


def test_one_colour_per_mode_name_in_every_panel():
    # The same mode gets the same colour whichever column its branch is in.
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rotornet_ctrl.plots._axes import mode_style

    cond = rc.FlightCondition.report_default()
    fig, axes = plt.subplots(1, 2)
    seen = {}
    for ax, (par, vals) in zip(axes, (("coning", np.linspace(10, 30, 4)),
                                      ("hub_radius", np.linspace(0.05, 0.2, 4))), strict=True):
        rc.parameter_sweep(cond, par, vals).plot(ax=ax)
        for line in ax.get_lines():
            name = line.get_label()
            if not name.startswith("_"):
                seen.setdefault(name, set()).add(matplotlib.colors.to_hex(line.get_color()))
    assert seen and all(len(c) == 1 for c in seen.values())
    for name, colours in seen.items():
        assert colours == {matplotlib.colors.to_hex(mode_style(name)["color"])}
    plt.close("all")


def test_angle_text_never_reads_minus_zero():
    from rotornet_ctrl.plots._axes import deg

    assert deg(-0.3) == "0" and deg(-0.0) == "0" and deg(-0.6) == "-1"
    assert deg(-90.0) == "-90" and deg(0.04, ".1f") == "0.0" and deg(-0.04, ".1f") == "0.0"


def _legend_texts(ax):
    leg = ax.get_legend()
    return [] if leg is None else [t.get_text() for t in leg.get_texts()]


def test_fig38_map_marks_the_stable_region_or_says_there_is_none():
    # A map built by hand with a known all-stable patch: the patch is outlined and in the
    # legend; with no stable point, each panel says so instead of showing nothing.
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rotornet_ctrl.augmentation.maps import GainPhaseMap

    gains = np.linspace(0.0, 0.5, 6)
    phases = np.radians(np.linspace(-180.0, 180.0, 9))
    G, P = np.meshgrid(gains, phases, indexing="ij")
    spiral = 0.1 - G * np.sin(-P)             # stable near phase -90 deg at large |A|
    other = -0.2 + 0.0 * G
    stable = (spiral < 0) & (other < 0)
    assert stable.any() and not stable.all()

    def make(st):
        return GainPhaseMap(gains, phases, spiral, other, np.zeros(G.shape, int),
                            np.zeros(G.shape), st, np.zeros(3, complex), 0, "stiff", None, None)

    fig = make(stable).plot()
    panels = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
    assert len(panels) == 2
    for ax in panels:
        assert "every root stable" in _legend_texts(ax)
        assert not any("no grid point" in t.get_text() for t in ax.texts)
    fig = make(np.zeros_like(stable)).plot()
    for ax in fig.axes:
        assert "every root stable" not in _legend_texts(ax)
    assert sum("no grid point has every root stable" in t.get_text()
               for ax in fig.axes for t in ax.texts) == 2
    plt.close("all")


def test_entry_and_boundary_results_plot(table1_run):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = table1_run.plot()                       # Fig 17b: four panels
    assert len(fig.axes) == 4
    # the two coning references are labelled with what they are (CR-247 p. 361)
    labels = _legend_texts(fig.axes[1])
    assert any(t.startswith("33 deg: shock-detachment") for t in labels)
    assert any(t.startswith("30 deg: design coning limit") for t in labels)
    assert len(table1_run.plot("motion").axes) == 5
    with pytest.raises(ValueError, match="kind"):
        table1_run.plot("trajectory")
    plt.close("all")


@pytest.mark.slow
def test_report_built_twice_is_byte_identical(tmp_path):
    # `rotornet report` run twice on one machine leaves `git status` clean: numbers at 10
    # significant digits, figures without version/date metadata.  Quick grids of the
    # sections whose files record computed numbers (trajectories, fits, sizing).
    from rotornet_ctrl.report import build_report

    only = ["entry", "thermal", "performance"]
    build_report(tmp_path / "a", quick=True, only=only)
    build_report(tmp_path / "b", quick=True, only=only)
    a = sorted(p.relative_to(tmp_path / "a") for p in (tmp_path / "a").rglob("*") if p.is_file())
    b = sorted(p.relative_to(tmp_path / "b") for p in (tmp_path / "b").rglob("*") if p.is_file())
    assert a == b and len(a) > 10
    differ = [str(p) for p in a if (tmp_path / "a" / p).read_bytes() != (tmp_path / "b" / p)
              .read_bytes()]
    assert differ == []

"""Cached, interpolated coned-net tables; the ``rotornet net`` command; the report section."""

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rotornet_ctrl.cli import main
from rotornet_ctrl.net import (
    STANDARD_NET,
    NetDesign,
    cache_path,
    coned_table,
    solve_coned_at_beta,
)
from rotornet_ctrl.net import table as table_mod

SMALL = dict(beta_max=math.radians(30.0), n_points=6)  # a fast table for cache tests


@pytest.fixture(scope="module")
def tab():
    return coned_table(STANDARD_NET, use_disk_cache=False)


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORNET_CACHE", str(tmp_path))
    table_mod._cached.cache_clear()
    yield tmp_path
    table_mod._cached.cache_clear()


def _count_builds(monkeypatch):
    calls = []
    real = table_mod.build_coned_table

    def counting(*a, **k):
        calls.append(1)
        return real(*a, **k)

    monkeypatch.setattr(table_mod, "build_coned_table", counting)
    return calls


def test_contract_fields_and_sizes(tab):
    # >= 40 B values (the issue), beta_b past 40 deg (the simulator)
    assert len(tab.loading) >= 40
    assert tab.beta_max >= math.radians(40)
    assert tab.loading_max == tab.loading[-1]
    for name in ("loading", "beta_hub", "drag_coefficient", "rc_over_r", "ic_over_i",
                 "hub_stress_over_sref", "cos_gamma_hub"):
        arr = getattr(tab, name)
        assert arr.shape == tab.loading.shape and np.all(np.isfinite(arr))
    assert np.allclose(tab.cos_gamma_hub, math.sqrt(1 - STANDARD_NET.hub_radius_over_Rref() ** 2))


def test_memory_cache_is_cheap(cache):
    t1 = coned_table(STANDARD_NET, **SMALL)
    assert coned_table(STANDARD_NET, **SMALL) is t1


def test_disk_cache_round_trip(cache, monkeypatch):
    t1 = coned_table(STANDARD_NET, **SMALL)
    path = cache_path(STANDARD_NET, **SMALL)
    assert path.exists() and path.parent == cache
    table_mod._cached.cache_clear()
    calls = _count_builds(monkeypatch)
    t2 = coned_table(STANDARD_NET, **SMALL)
    assert calls == []  # loaded, not rebuilt
    for name in table_mod._ARRAYS:
        assert np.array_equal(getattr(t1, name), getattr(t2, name))


@pytest.mark.parametrize("damage", ["garbage", "stale_key", "nan", "truncated"])
def test_corrupt_or_stale_cache_is_recomputed(cache, monkeypatch, damage):
    good = coned_table(STANDARD_NET, **SMALL)
    path = cache_path(STANDARD_NET, **SMALL)
    if damage == "garbage":
        path.write_bytes(b"not an npz file")
    elif damage == "truncated":
        path.write_bytes(path.read_bytes()[:200])
    else:
        with np.load(path) as f:
            data = {k: f[k] for k in f.files}
        if damage == "stale_key":
            data["key"] = np.array("0" * 64)
            data["drag_coefficient"] = data["drag_coefficient"] * 0 + 9.0
        else:
            data["drag_coefficient"] = data["drag_coefficient"].copy()
            data["drag_coefficient"][2] = np.nan
        with open(path, "wb") as fh:
            np.savez(fh, **data)
    table_mod._cached.cache_clear()
    calls = _count_builds(monkeypatch)
    t = coned_table(STANDARD_NET, **SMALL)
    assert calls == [1]
    assert np.array_equal(t.drag_coefficient, good.drag_coefficient)
    # and the file was rewritten with the good table
    table_mod._cached.cache_clear()
    calls.clear()
    coned_table(STANDARD_NET, **SMALL)
    assert calls == []


def test_cache_key_depends_on_design():
    assert cache_path(STANDARD_NET) != cache_path(NetDesign(hub_radius_over_R=0.1))
    assert cache_path(STANDARD_NET) != cache_path(STANDARD_NET, n_points=41)


def test_cache_key_hashes_the_solver_source():
    # Issue 15: the key is what produced the table.  Every solver module's own source
    # file is hashed (the text on disk equals the imported module's file).
    import hashlib
    import importlib

    spec = table_mod._key_spec(STANDARD_NET, table_mod.DEFAULT_BETA_MAX,
                               table_mod.DEFAULT_N_POINTS)
    assert set(spec["solver_source_sha256"]) == set(table_mod.SOLVER_MODULES)
    for name in ("rotornet_ctrl.net.coned", "rotornet_ctrl.net.geometry",
                 "rotornet_ctrl.net.table"):
        src = open(importlib.import_module(name).__file__, "rb").read()
        assert spec["solver_source_sha256"][name] == hashlib.sha256(src).hexdigest()
    assert len(table_mod.cache_key()) == 64


@pytest.mark.parametrize("module", ["rotornet_ctrl.net.coned", "rotornet_ctrl.net.geometry",
                                    "rotornet_ctrl.net.table"])
def test_changed_solver_code_invalidates_the_cached_table(cache, monkeypatch, module):
    # Issue 15: a table made by different physics must not be reused.  A table is
    # cached; then one solver module's source text changes (monkeypatched: a
    # one-character edit of a number, as a changed solver would be); the old file is
    # not loaded (a new key, a new file, a rebuild); restoring the source finds the
    # old file again without a rebuild.
    coned_table(STANDARD_NET, **SMALL)
    old_path = cache_path(STANDARD_NET, **SMALL)
    assert old_path.exists()
    real = table_mod._solver_sources

    def edited():
        src = dict(real())
        src[module] = src[module].replace(b"0", b"1", 1)
        return src

    monkeypatch.setattr(table_mod, "_solver_sources", edited)
    table_mod._cached.cache_clear()
    calls = _count_builds(monkeypatch)
    new_path = cache_path(STANDARD_NET, **SMALL)
    assert new_path != old_path
    coned_table(STANDARD_NET, **SMALL)
    assert calls == [1] and new_path.exists()
    # a file stored under the old key and copied to the new name is refused (key check)
    new_path.write_bytes(old_path.read_bytes())
    table_mod._cached.cache_clear()
    coned_table(STANDARD_NET, **SMALL)
    assert calls == [1, 1]
    monkeypatch.setattr(table_mod, "_solver_sources", real)
    table_mod._cached.cache_clear()
    coned_table(STANDARD_NET, **SMALL)
    assert calls == [1, 1]  # the original source's table, loaded


def test_changed_library_version_invalidates_the_key(monkeypatch):
    # solve_bvp and the interpolants come from scipy/numpy: a new version is a new key
    k = table_mod.cache_key(STANDARD_NET)
    monkeypatch.setattr(table_mod.scipy, "__version__", "0.0.0-test")
    assert table_mod.cache_key(STANDARD_NET) != k


@pytest.mark.parametrize("where,exc", [("savez", OSError("No space left on device")),
                                       ("replace", OSError("Read-only file system")),
                                       ("savez", RuntimeError("interrupted"))])
def test_failed_save_leaves_no_temporary_file(cache, monkeypatch, where, exc):
    # Issue 15: a failed save leaves nothing behind.  A valid table is on disk; a
    # rebuild's save then fails while writing (full disk) or renaming (read-only):
    # no temporary file remains, the valid file is byte-for-byte untouched, and an
    # OSError only costs the cache (the table is still returned); any other error
    # propagates, still without a temporary file.
    coned_table(STANDARD_NET, **SMALL)
    path = cache_path(STANDARD_NET, **SMALL)
    before = path.read_bytes()
    table = table_mod.build_coned_table(STANDARD_NET, **SMALL)

    def fail(*a, **k):
        raise exc

    if where == "savez":
        monkeypatch.setattr(table_mod.np, "savez", fail)
    else:
        monkeypatch.setattr(table_mod.os, "replace", fail)
    if isinstance(exc, OSError):
        assert table_mod._save(path, "k" * 64, table) is False
    else:
        with pytest.raises(RuntimeError):
            table_mod._save(path, "k" * 64, table)
    assert sorted(p.name for p in cache.iterdir()) == [path.name]
    assert path.read_bytes() == before


def test_unwritable_cache_still_returns_the_table(cache, monkeypatch):
    # the whole path through coned_table: the save fails, nothing is left, the table is
    # computed and returned (and equals the in-memory build)
    monkeypatch.setattr(table_mod.np, "savez",
                        lambda *a, **k: (_ for _ in ()).throw(OSError("No space left")))
    t = coned_table(STANDARD_NET, **SMALL)
    assert list(cache.iterdir()) == []
    ref = table_mod.build_coned_table(STANDARD_NET, **SMALL)
    assert np.array_equal(t.drag_coefficient, ref.drag_coefficient)


def test_interpolation_against_direct_solution(tab):
    # Off-grid points (1 deg table): PCHIP error O(h^3) ~ 1e-5 on these smooth
    # curves; tolerance 1e-4 relative.
    for deg in (7.5, 22.3, 33.0, 44.7):
        b = math.radians(deg)
        s = solve_coned_at_beta(b)
        assert tab.drag_coefficient_at(b) == pytest.approx(s.drag_coefficient, rel=1e-4)
        assert tab.loading_from_beta_hub(b) == pytest.approx(s.loading, rel=1e-4)
        assert tab.rc_over_r_at(b) == pytest.approx(s.rc_over_r, rel=1e-4)
        assert tab.ic_over_i_at(b) == pytest.approx(s.ic_over_i, rel=1e-4)
        assert tab.hub_stress_over_sref_at(b) == pytest.approx(s.hub_stress_over_sref, rel=1e-4)
        assert tab.beta_hub_from_loading(s.loading) == pytest.approx(b, rel=1e-4)


def test_derivative_of_rc(tab):
    # PCHIP derivative against a central difference of the interpolant between
    # knots (h = 1e-5: truncation 1e-10, rounding 1e-11 -> 1e-6 relative), and
    # against a central difference of direct solutions (h = 0.5 deg: truncation
    # ~1e-4 relative; the interpolant's derivative is O(h^2) ~ 1e-3 accurate ->
    # 5e-3 relative); 0 at beta_b = 0 by symmetry.
    for deg in (5.5, 20.5, 35.5):
        b = math.radians(deg)
        h = 1e-5
        fd = (tab.rc_over_r_at(b + h) - tab.rc_over_r_at(b - h)) / (2 * h)
        assert tab.d_rc_over_r_d_beta(b) == pytest.approx(fd, rel=1e-6)
        H = math.radians(0.5)
        up, down = solve_coned_at_beta(b + H), solve_coned_at_beta(b - H)
        fd2 = (up.rc_over_r - down.rc_over_r) / (2 * H)
        assert tab.d_rc_over_r_d_beta(b) == pytest.approx(fd2, rel=5e-3)
    assert tab.d_rc_over_r_d_beta(0.0) == 0.0


def test_vectorised(tab):
    b = np.radians([0.0, 10.0, 30.0])
    out = tab.drag_coefficient_at(b)
    assert out.shape == (3,)
    assert out[1] == tab.drag_coefficient_at(b[1])


@settings(max_examples=80, deadline=None)
@given(st.floats(0.0, 1.0), st.floats(0.0, 1.0))
def test_monotone_beta_of_b_and_cd_of_beta(u1, u2):
    tab = coned_table(STANDARD_NET, use_disk_cache=False)
    lo, hi = sorted((u1, u2))
    if hi - lo < 1e-9:
        return
    B1, B2 = lo * tab.loading_max, hi * tab.loading_max
    assert tab.beta_hub_from_loading(B2) > tab.beta_hub_from_loading(B1)
    b1, b2 = lo * tab.beta_max, hi * tab.beta_max
    # C_D = 2 - O(beta^2) near the flat disk: below ~1e-4 rad of separation the
    # decrease is under the float resolution of 2.0, so only non-increase is testable.
    if b2 - b1 > 1e-4:
        assert tab.drag_coefficient_at(b2) < tab.drag_coefficient_at(b1)
    else:
        assert tab.drag_coefficient_at(b2) <= tab.drag_coefficient_at(b1)
    assert tab.rc_over_r_at(b2) <= tab.rc_over_r_at(b1)


def test_out_of_range_raises(tab):
    with pytest.raises(ValueError, match=r"beta_hub.*\[0, 50\] deg"):
        tab.drag_coefficient_at(math.radians(55))
    with pytest.raises(ValueError, match="beta_hub"):
        tab.rc_over_r_at(-0.01)
    with pytest.raises(ValueError, match="beta_hub"):
        tab.ic_over_i_at(float("nan"))
    with pytest.raises(ValueError, match="loading"):
        tab.beta_hub_from_loading(tab.loading_max * 1.01)
    with pytest.raises(ValueError, match="loading"):
        tab.beta_hub_from_loading(np.array([0.1, -0.1]))


# --- command line -----------------------------------------------------------------


def test_cli_json_table(cache, capsys):
    assert main(["net", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    # Section III: R/R_ref = 0.94 (sin 70 deg, 2 digits)
    assert out["truncation_radius_over_Rref"] == pytest.approx(0.94, abs=0.005)
    assert out["effective_radius_over_Rref"] == pytest.approx(0.94 * 1.05, abs=0.005)
    assert out["hub_cap_in_drag_coefficient"] is True
    rows = out["table"]
    assert len(rows) >= 40
    for key in ("beta_hub_deg", "beta_hub_rad", "drag_coefficient", "Rc_over_R", "Ic_over_I",
                "hub_stress_over_sref", "loading"):
        assert key in rows[0]
    assert rows[0]["drag_coefficient"] == pytest.approx(2.0, abs=1e-8)
    # the default hub ring is the report's b/R = 0.15 (Sections II, X); the flat net alone
    # then carries 2 (1 - 0.15^2) = 1.955 of the flat C_D, the hub cap 2 (0.15)^2 = 0.045
    assert out["hub_radius_over_R"] == 0.15
    assert out["hub_cap_drag_coefficient"] == pytest.approx(0.045, rel=1e-12)
    assert rows[0]["drag_coefficient_net"] == pytest.approx(1.955, abs=1e-8)
    assert main(["net", "--hub-radius", "0.075", "--loading", "0.2", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["hub_radius_over_R"] == 0.075


def test_cli_single_loading(cache, capsys):
    assert main(["net", "--loading", "0.2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["beta_hub_deg"] == pytest.approx(math.degrees(out["beta_hub_rad"]))
    assert 20 < out["beta_hub_deg"] < 40
    assert main(["net", "--loading", "0.1", "--gamma-tip", "65", "--hub-radius", "0.1",
                 "--tip-mass-ratio", "0.5"]) == 0
    text = capsys.readouterr().out
    assert "beta_b" in text and "C_D" in text


@pytest.mark.parametrize("argv, word", [
    (["--gamma-tip", "95"], "gamma_tip"),
    (["--gamma-tip", "0"], "gamma_tip"),
    (["--gamma-tip", "nan"], "gamma_tip"),
    (["--hub-radius", "-0.1"], "hub_radius"),
    (["--hub-radius", "nan"], "hub_radius"),
    (["--tip-mass-ratio", "0"], "tip_mass_ratio"),
    (["--tip-mass-ratio", "-1"], "tip_mass_ratio"),
    (["--loading", "-1"], "loading"),
    (["--loading", "nan"], "loading"),
    (["--tab-radius-increase", "-0.05"], "tab_radius_increase"),
])
def test_cli_bad_input(argv, word, capsys):
    assert main(["net", *argv]) == 2
    err = capsys.readouterr().err
    assert word in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


# --- report ----------------------------------------------------------------------


def test_report_section(cache, tmp_path):
    from rotornet_ctrl.report import sec_net

    out = tmp_path / "rep"
    out.mkdir()
    arts = sec_net.build(out, quick=True)
    rebuilt = {a.rebuilds for a in arts}
    for k in range(4, 13):
        assert f"Fig {k}" in rebuilt
    for a in arts:
        assert a.path.exists() and a.path.stat().st_size > 0 and a.caption
    assert {a.path.suffix for a in arts} == {".png", ".csv"}

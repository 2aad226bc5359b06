"""One Monte Carlo sample: build the perturbed model, fly it, read back what ran.

:func:`build_sample` turns a case and a sample's draws into the objects that fly
(:class:`SampleModel`: the perturbed :class:`~rotornet_ctrl.entry.case.EntryCase` with
its atmosphere and rotor, the spin actuator, the start spin, the stability vehicle);
:func:`run_sample` flies it with :func:`rotornet_ctrl.entry.dispatch.run_case` (the
one path ``rotornet simulate`` takes) and returns the table row: the dispersions READ
BACK from the model that ran (not from the sampler) and the outputs.

Every quantity SI except the output columns named with their units
(:data:`OUTPUT_COLUMNS`).
"""

import dataclasses
import functools
import math
import os
import sys

import numpy as np

from rotornet_ctrl import constants as c
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.montecarlo import dispersions as dsp

__all__ = ["StudySpec", "SampleModel", "build_sample", "run_sample", "run_batch",
           "OUTPUT_COLUMNS", "STABILITY_COLUMNS", "columns", "limits"]

#: Output columns (float64 but ``end_kind``) and their units.
OUTPUT_COLUMNS = {
    "max_deceleration_g": "g", "max_temperature_degF": "degF", "max_coning_deg": "deg",
    "min_margin": "-", "spin_impulse_N_m_s": "N m s", "propellant_kg": "kg",
    "final_time_s": "s", "final_altitude_m": "m", "final_speed_m_s": "m/s",
    "end_kind": "-",
}
#: Columns of the frozen-time stability check.
STABILITY_COLUMNS = {"max_growth_rate_1_s": "1/s", "worst_damping": "-"}
#: Frozen-time points along each sample's trajectory (evenly spaced in time).
STABILITY_POINTS = 12


@dataclasses.dataclass(frozen=True)
class StudySpec:
    """What every sample of a study shares (picklable: sent to the workers).

    Attributes
    ----------
    case : EntryCase
        The nominal case (its own ``dispersions`` are ignored here: ``dispersions``).
    dispersions : tuple of Distribution
        The study's dispersions.
    seed : int
        Root seed; sample i draws from ``SeedSequence(seed).spawn(n)[i]``.
    n : int
        Number of samples.
    spin : tuple
        ``(kind, mode, actuator options, controller options)`` of the spin loop
        (:func:`rotornet_ctrl.entry.dispatch.spin_settings`); kind None: open loop.
    stability_check : bool
        Run the frozen-time stability check along each trajectory.
    stability_vehicle : FlightCondition or None
        The case's nominal vehicle for the check (``flight_cases.case_vehicle``).
    gains : AugmentationGains or GainSchedule or None
        The augmentation loop of the check (a gains file); None: the unaugmented
        vehicle's frozen-time modes.
    guidance : str or None
        ``"none"`` or ``"equilibrium-glide"``: every sample is the 3-DOF lifting run of
        the case's ``[guidance]``/``[aerodynamics]`` with this guidance (as ``rotornet
        simulate --guidance``); None: the planar run.
    """

    case: object
    dispersions: tuple
    seed: int
    n: int
    spin: tuple
    stability_check: bool = False
    stability_vehicle: object = None
    gains: object = None
    guidance: str = None


@dataclasses.dataclass(frozen=True)
class SampleModel:
    """The objects one sample flies (SI).

    Attributes
    ----------
    case : EntryCase
        The perturbed case (atmosphere, masses, rotor, entry state, program).
    actuator : object or None
        The spin actuator (authority and sign applied), None for open loop.
    omega0 : float or None
        Start spin of the spin loop (rad/s) (its rule's value plus the offset), or None
        for the controller's own rule.
    omega0_rule : float or None
        The rule's value the offset was added to (rad/s).
    vehicle : FlightCondition or None
        The stability check's vehicle (cg height, masses applied).
    sensor_lag : float
        Added to the gains' gyro lag in the stability check (s).
    controller_class : callable or None
        Builds the spin controller (a noisy spin-rate sensor), None: the plain one.
    aero : AeroTable or None
        A guidance run's aerodynamic table with the C_D scale applied
        (:func:`scaled_aero_table`); None: the case net's own.
    cg_offset : tuple or None
        ``(e over R, azimuth (rad))`` of the lateral cg offset flown (the case's
        ``[aerodynamics]`` one plus the draws), None: no such dispersion.
    """

    case: object
    actuator: object = None
    omega0: float = None
    omega0_rule: float = None
    vehicle: object = None
    sensor_lag: float = 0.0
    controller_class: object = None
    aero: object = None
    cg_offset: tuple = None


def _spin_start(case, mode, rotor):
    """The spin loop's start rule (``run_closed_loop``'s default omega0), rad/s."""
    from rotornet_ctrl.guidance import spin as gs

    return gs._program_start(case, rotor) if mode == "program" else gs.initial_spin_rate(case,
                                                                                         rotor)


def build_sample(study, draws):
    """The :class:`SampleModel` of one sample's draws ``{key: value (SI)}``."""
    from rotornet_ctrl.entry.rotor import RotorModel

    case = study.case
    d = draws
    rep = {}
    atm = case.atmosphere
    if "density_scale" in d or "density_perturbation" in d:
        path = None
        if "density_perturbation" in d:
            spec = next(x for x in study.dispersions if x.key == "density_perturbation")
            lo = max(atm.h_min, case.end.floor_altitude - 2000.0)
            hi = min(atm.h_max, case.end.exit_altitude + 2000.0)
            path = dsp.gauss_markov_path(d["density_perturbation"], spec.sigma,
                                         spec.correlation_length, lo, hi)
        atm = dsp.DispersedAtmosphere(atm, d.get("density_scale", 1.0), path)
        rep["atmosphere"] = atm
    if "entry_velocity" in d or "entry_angle" in d:
        rep["entry"] = dataclasses.replace(
            case.entry, velocity=case.entry.velocity + d.get("entry_velocity", 0.0),
            angle=case.entry.angle + d.get("entry_angle", 0.0))
    rotor_rep = {}
    if "rotor_mass" in d:
        rotor_rep["mass"] = case.rotor.mass + d["rotor_mass"]
    if "strength_scale" in d:
        rotor_rep["strength_scale"] = case.rotor.strength_scale * d["strength_scale"]
    if "drag_coefficient_scale" in d:
        rotor_rep["drag_scale"] = case.rotor.drag_scale * d["drag_coefficient_scale"]
        if case.program.kind == "constant-cd":  # the same coning flown: its drag k times
            rep["program"] = dataclasses.replace(
                case.program,
                drag_coefficient=case.program.drag_coefficient * d["drag_coefficient_scale"])
    if rotor_rep:
        rep["rotor"] = dataclasses.replace(case.rotor, **rotor_rep)
    if "payload_mass" in d or "rotor_mass" in d:
        # W + dW, not (W/g0 + dm) g0: a zero offset leaves the weight bit for bit
        rep["weight"] = case.weight + (d.get("payload_mass", 0.0) + d.get("rotor_mass", 0.0)) \
            * c.G0
    if "initial_spin_rate" in d and study.spin[0] is None:
        rep["program"] = dataclasses.replace(
            rep.get("program", case.program),
            initial_spin_rate=case.program.initial_spin_rate + d["initial_spin_rate"])
    pcase = dataclasses.replace(case, **rep) if rep else case
    actuator = omega0 = rule = None
    kind, mode = study.spin[0], study.spin[1]
    controller = None
    if kind is not None:
        from rotornet_ctrl.entry.dispatch import build_actuator

        if "sensor_noise" in d:
            spec = next(x for x in study.dispersions if x.key == "sensor_noise")
            noise = dsp.gauss_markov_path(d["sensor_noise"], spec.sigma,
                                          spec.correlation_length, 0.0, pcase.end.max_time)
            controller = dsp.noisy_controller(noise)

        actuator = build_actuator(pcase, kind, study.spin[2])
        if "actuator_authority" in d:
            actuator = actuator.with_authority(actuator.authority * d["actuator_authority"])
        if "actuator_sign" in d:
            actuator = dsp.SignedActuator(actuator, d["actuator_sign"])
        if "initial_spin_rate" in d:
            rule = _spin_start(pcase, mode, RotorModel(pcase.rotor))
            omega0 = rule + d["initial_spin_rate"]
    cg_offset = None
    if "cg_lateral_offset" in d or "cg_offset_azimuth" in d:
        e0, az0 = _nominal_cg_offset(study)
        cg_offset = (e0 + d.get("cg_lateral_offset", 0.0) / pcase.radius,
                     az0 + d.get("cg_offset_azimuth", 0.0))
    aero = None
    if study.guidance is not None and "drag_coefficient_scale" in d:
        aero = scaled_aero_table(nominal_aero_table(pcase), d["drag_coefficient_scale"])
    vehicle = None
    if study.stability_check:
        base = study.stability_vehicle
        changes = {}
        if "cg_height" in d:
            changes["cg_height"] = float(base.cg_height) + d["cg_height"]
        if "payload_mass" in d or "rotor_mass" in d:
            changes["payload_mass"] = float(base.payload_mass) + d.get("payload_mass", 0.0)
            changes["net_mass"] = float(base.net_mass) + d.get("rotor_mass", 0.0)
        vehicle = base.rebalanced(**changes) if changes else base
    return SampleModel(pcase, actuator, omega0, rule, vehicle, d.get("sensor_lag", 0.0),
                       controller, aero, cg_offset)


_CG_KEYS = ("cg_lateral_offset", "cg_offset_azimuth")


def sample_guidance(case, dispersions, guidance):
    """The guidance a study's samples fly (:func:`~rotornet_ctrl.montecarlo.study.prepare_study`
    sets ``StudySpec.guidance`` to it): ``guidance``, or ``"none"`` (the 3-DOF run, as
    ``rotornet simulate --guidance none``) when no guidance is given and a lateral cg
    offset is dispersed or set by the case's ``[aerodynamics]``: its lift exists only
    there (the planar run refuses a case's offset)."""
    if guidance is None and any(d.key in _CG_KEYS for d in dispersions):
        return "none"
    if guidance is None:
        from rotornet_ctrl.guidance.glide import case_has_cg_offset

        if case_has_cg_offset(case):
            return "none"
    return guidance


def _nominal_cg_offset(study):
    """(e over R, azimuth (rad)) of the case's own ``[aerodynamics]`` table."""
    return _case_cg_offset(study.case, study.guidance)


@functools.lru_cache(maxsize=64)
def _case_cg_offset(case, guidance):
    # cached per case: reading the spec can build a rotor model (~30 ms, a whole run)
    from rotornet_ctrl.guidance.glide import load_glide_spec

    spec = load_glide_spec(case, guidance)
    return spec.cg_lateral_offset, spec.cg_offset_azimuth


def nominal_aero_table(case):
    """The aerodynamic table a guidance run of ``case`` flies by default (the net's)."""
    from rotornet_ctrl.aero.table import aero_table
    from rotornet_ctrl.entry.rotor import RotorModel

    return aero_table(RotorModel(case.rotor).table.design)


def scaled_aero_table(table, k):
    """``table`` with its pressure-force coefficients times ``k`` (the C_D scale).

    The C_D scale is a factor on the Newtonian pressure (its stagnation coefficient):
    every coefficient of a pressure force or moment (C_D, C_L, C_A, C_N, C_m) is k times,
    while L/D, the centre of pressure, the rim heating ratio and the rim coning are
    ratios or geometry and stay.  The planar run's C_D(beta_b) factor
    (``RotorSpec.drag_scale``) is the same factor at alpha = 0.
    """
    if k == 1.0:
        return table
    return dataclasses.replace(
        table, drag=k * table.drag, lift=k * table.lift, axial_force=k * table.axial_force,
        normal_force=k * table.normal_force, moment=k * table.moment,
        lift_to_drag_ratio=table.lift_to_drag_ratio)


def read_back(study, model, run=None, applied=None):
    """The applied dispersions ``{disp_<key>: value}``, read from the model that ran.

    Factors as the ratio of the model's value to the nominal, offsets as the
    difference; the density perturbation as delta(h) = ln(rho/(scale rho_0)) of the
    atmosphere that flew, at the run's peak-deceleration altitude; the actuator and
    start spin from the controller that flew; the sensor lag from the loop the
    stability check built (``applied``).  ``run`` None (the run failed): from the
    built model, the density perturbation and sensor lag NaN (nothing flew).
    """
    nom = study.case
    pc = model.case
    out = {}
    entry = run.entry if run is not None else None
    cl = run.closed_loop if run is not None else None
    actuator = cl.controller.actuator if cl is not None else model.actuator
    for d in study.dispersions:
        k = d.key
        if k == "density_scale":
            val = pc.atmosphere.scale
        elif k == "density_perturbation":
            val = pc.atmosphere.perturbation(float(entry.max_deceleration.h)) \
                if entry is not None else math.nan
        elif k == "entry_velocity":
            val = pc.entry.velocity - nom.entry.velocity
        elif k == "entry_angle":
            val = pc.entry.angle - nom.entry.angle
        elif k == "payload_mass":
            val = (pc.mass - pc.rotor.mass) - (nom.mass - nom.rotor.mass)
        elif k == "rotor_mass":
            val = pc.rotor.mass - nom.rotor.mass
        elif k == "drag_coefficient_scale":
            val = pc.rotor.drag_scale / nom.rotor.drag_scale
            if run is not None and run.guided is not None and run.guided[1].aerodynamics:
                # the lifting run's C_D as flown, over the nominal table's at the same
                # coning and incidence, at the peak-deceleration row
                i = int(np.argmax(entry.deceleration))
                nominal = nominal_aero_table(nom).at_coning(float(entry.beta_b[i]))
                val = float(entry.drag_coefficient[i]) / nominal.drag(
                    abs(float(run.guided[0].alpha[i])))
        elif k == "strength_scale":
            val = pc.rotor.strength_scale / nom.rotor.strength_scale
        elif k == "initial_spin_rate":
            if study.spin[0] is not None:
                w0 = cl.controller.initial_spin_rate if cl is not None else model.omega0
                val = w0 - model.omega0_rule
            else:
                val = (float(entry.omega[0]) if entry is not None else
                       pc.program.initial_spin_rate) - nom.program.initial_spin_rate
        elif k == "sensor_lag":  # the gyro lag of the loop checked, less the gains file's
            val = (applied or {}).get("sensor_lag", math.nan)
        elif k == "sensor_noise":  # RMS of the noise the flown controller saw, 0..t_end
            if cl is None:
                val = math.nan
            else:
                nz = cl.controller.sensor_noise
                ts = np.asarray(entry.t, float)
                val = math.sqrt(float(np.mean([nz.value(min(max(t, nz.x0), nz.x1)) ** 2
                                               for t in ts])))
        elif k in _CG_KEYS:  # the offset the run's spec flew (or the built model's)
            e0, az0 = _nominal_cg_offset(study)
            if run is not None and run.guided is not None:
                spec = run.guided[1]
                if k == "cg_lateral_offset":
                    val = (spec.cg_lateral_offset - e0) * pc.radius
                else:  # the bank angle flown (constant: the payload's roll is held)
                    val = float(run.guided[0].bank[0]) - az0
            elif k == "cg_lateral_offset":
                val = (model.cg_offset[0] - e0) * pc.radius
            else:
                val = model.cg_offset[1] - az0
        elif k == "cg_height":
            val = float(model.vehicle.cg_height) - float(study.stability_vehicle.cg_height)
        elif k == "actuator_authority":
            from rotornet_ctrl.entry.dispatch import build_actuator

            nominal = build_actuator(nom, study.spin[0], study.spin[2])
            val = actuator.authority / nominal.authority
        elif k == "actuator_sign":
            val = getattr(actuator, "sign", 1.0)
        else:  # pragma: no cover - DISPERSION_KEYS and this list move together
            raise KeyError(k)
        out[f"disp_{k}"] = float(val)
    return out


def _outputs(study, model, run):
    e = run.entry
    cl = run.closed_loop
    margins = np.asarray(e.margin, float)
    finite = margins[np.isfinite(margins)]
    out = {
        "max_deceleration_g": float(e.max_deceleration.value) / c.G0,
        "max_temperature_degF": float(e.max_temperature.value) * 1.8 - 459.67,
        "max_coning_deg": math.degrees(float(e.max_coning.value)),
        "min_margin": float(finite.min()) if finite.size else math.nan,
        "spin_impulse_N_m_s": float(cl.spin_impulse_N_m_s) if cl is not None else 0.0,
        "propellant_kg": float(cl.propellant_kg) if cl is not None else 0.0,
        "final_time_s": float(e.t[-1]), "final_altitude_m": float(e.h[-1]),
        "final_speed_m_s": float(e.u[-1]), "end_kind": str(e.termination_kind),
    }
    if study.stability_check and study.gains is not None:
        out.update(_augmented_check(study, model, e))
    elif study.stability_check:
        from rotornet_ctrl.stability.trajectory import trajectory_modes

        ts = trajectory_modes(e, n_points=STABILITY_POINTS, vehicle=model.vehicle)
        lam = np.asarray(ts.eigenvalues).ravel()
        mag = np.abs(lam)
        live = mag > 1e-9 * max(float(mag.max()), 1e-300)
        out["max_growth_rate_1_s"] = float(np.max(ts.max_growth_rate_per_s))
        out["worst_damping"] = float(np.min(-lam.real[live] / mag[live]))
    return out


def stability_indices(result):
    """Trajectory samples of the frozen-time check: STABILITY_POINTS evenly in time."""
    t = np.asarray(result.t, float)
    idx = np.unique(np.searchsorted(t, np.linspace(t[0], t[-1], STABILITY_POINTS)))
    return idx[idx < t.size]


def _augmented_check(study, model, result):
    """Largest growth rate and least damping of the augmented loop along ``result``.

    At each frozen point the case vehicle's condition
    (``FlightCondition.from_trajectory_point``), the gains there (``gains_at``: a
    schedule is interpolated), their gyro lag plus the sample's sensor lag, and the
    closed loop's roots (``closed_loop_eigenvalues``, ignorable states dropped); the
    verdict's largest growth rate (``stability.verdict``) and the least damping
    ratio (``damping_ratio``).
    """
    from rotornet_ctrl import dynamics
    from rotornet_ctrl.augmentation.loop import closed_loop_eigenvalues, damping_ratio
    from rotornet_ctrl.augmentation.plant import loop_plant
    from rotornet_ctrl.augmentation.tuning import gains_at
    from rotornet_ctrl.stability.verdict import verdict

    veh = model.vehicle.vehicle()
    growth, zeta = -math.inf, math.inf
    lag_added = math.nan
    for i in stability_indices(result):
        cond = dynamics.FlightCondition.from_trajectory_point(result, int(i), **veh)
        g0 = gains_at(study.gains, cond)
        g = dataclasses.replace(g0, gyro_lag=g0.gyro_lag + model.sensor_lag) \
            if model.sensor_lag else g0
        lag_added = g.gyro_lag - g0.gyro_lag
        # the rigid cone: the 8-DOF model the Monte Carlo flies and the gains are tuned on
        w = closed_loop_eigenvalues(loop_plant(cond, "rigid"), g.gain, g.phase, g.ks, g.cs,
                                    g.gyro_lag, servo_lag=g.servo_lag)[0]
        growth = max(growth, float(verdict(w, 0).max_growth_rate_per_s))
        zeta = min(zeta, float(np.min(damping_ratio(w))))
    return {"max_growth_rate_1_s": growth, "worst_damping": zeta, "_sensor_lag": lag_added}


def columns(study):
    """``{column: units}`` of the study's table, in table order."""
    cols = {"sample": "-", "status": "-", "reason": "-"}
    for d in study.dispersions:
        cols[f"disp_{d.key}"] = dsp.column_units(d.key)
    cols.update(OUTPUT_COLUMNS)
    if study.stability_check:
        cols.update(STABILITY_COLUMNS)
    return cols


def limits(study):
    """The manifest's limits (issue 14 contract), from the nominal case and spin loop."""
    from rotornet_ctrl.entry.rotor import RotorModel

    case = study.case
    rotor = RotorModel(case.rotor)
    t_lim = rotor.temperature_limit
    out = {
        "coning": {"column": "max_coning_deg", "bound": "max",
                   "value": math.degrees(case.max_coning), "units": "deg",
                   "source": "the case's shock-detachment limit (program.max_coning)",
                   "events": ["shock-detachment"]},
        "temperature": {"column": "max_temperature_degF", "bound": "max",
                        "value": t_lim * 1.8 - 459.67, "units": "degF",
                        "source": (f"{rotor.material.name}: zero-strength temperature"
                                   if t_lim == rotor.t_zero
                                   else "the case's rotor.max_temperature"),
                        "events": ["temperature-limit"]},
    }
    kind = study.spin[0]
    if kind is not None:
        mm = dict(study.spin[3]).get("min_margin", 0.5 * case.rotor.margin_of_safety)
        out["margin"] = {"column": "min_margin", "bound": "min", "value": float(mm),
                         "units": "-", "source": "the spin controller's minimum margin "
                         "(spin_control.min_margin; default half the design M.S.)",
                         "events": ["hub-stress-ultimate"]}
    else:
        out["margin"] = {"column": "min_margin", "bound": "min", "value": 0.0, "units": "-",
                         "source": "hub stress at the ultimate strength (margin 0)",
                         "events": ["hub-stress-ultimate"]}
    if study.stability_check:
        out["stability"] = {"column": "max_growth_rate_1_s", "bound": "max", "value": 0.0,
                            "units": "1/s", "source": "frozen-time roots in the left half-plane"}
    return out


def run_sample(study, index):
    """Fly sample ``index`` of ``study``; return its row (dict: column -> value).

    A sample whose model cannot be built or whose run fails (ValueError,
    ComputationError: a drawn factor <= 0, an integrator failure ...) gives a row with
    ``status = "failed"``, the message as ``reason`` and NaN outputs: never dropped.
    """
    from rotornet_ctrl.entry.dispatch import run_case

    draws = dsp.draw_values(study.dispersions, study.seed, index)
    row = {"sample": int(index)}
    model = None
    try:
        model = build_sample(study, draws)
        run = run_case(model.case, spin=study.spin, actuator=model.actuator,
                       omega0=model.omega0, controller_class=model.controller_class,
                       guidance=study.guidance, aero=model.aero, cg_offset=model.cg_offset)
        out = _outputs(study, model, run)
        applied = {"sensor_lag": out.pop("_sensor_lag", math.nan)}
        disp = read_back(study, model, run, applied)
        row.update(status="ok", reason=str(run.entry.termination), **disp, **out)
    except _FAILURES as exc:
        row.update(status="failed", reason=f"{type(exc).__name__}: {exc}")
        for col in columns(study):
            if col.startswith("disp_") or col in OUTPUT_COLUMNS or col in STABILITY_COLUMNS:
                row[col] = "" if col == "end_kind" else math.nan
        if model is not None:  # what the built model holds, though its run failed
            try:
                row.update(read_back(study, model))
            except _FAILURES:
                pass
    return row


# What a sample's physics may raise (a bad draw, a failed integration): recorded as a
# failed sample.  Anything else is a bug and stops the study.
_FAILURES = (ValueError, ComputationError, ArithmeticError)


def run_batch(study, start, stop):
    """Rows of samples ``start .. stop-1`` and the batch's log (worker, wall and CPU time)."""
    import time

    t0, c0 = time.perf_counter(), time.process_time()
    rows = [run_sample(study, i) for i in range(start, stop)]
    worker = f"pid {os.getpid()}"
    # a Dask worker has distributed imported; anywhere else importing it only to find
    # no worker would cost a process half a second
    if "distributed" in sys.modules:
        try:
            worker = str(sys.modules["distributed"].get_worker().name)
        except ValueError:
            pass
    return rows, {"start": start, "stop": stop, "wall_s": time.perf_counter() - t0,
                  "cpu_s": time.process_time() - c0, "worker": worker}

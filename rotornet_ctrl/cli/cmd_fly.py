"""``rotornet fly CASE``: the entry flown with attitude dynamics and the augmentation loop."""

import csv
import json
import math
from pathlib import Path

COMMAND = "fly"
HELP = ("fly an entry case with the nonlinear payload/hub/net model and the gyro/actuator "
        "loop: tilt, stroke, saturation, spin histories")

#: --disturbance keys: (report unit of a bare number, SI unit, Disturbance field)
_DISTURBANCES = {
    "tilt": ("deg", "rad", "tilt"),
    "rate": ("deg/s", "rad/s", "tilt_rate"),
    "moment": ("ft*lbf", "N*m", "moment"),
    "cg-offset": ("ft", "m", "cg_offset"),
}


def add_arguments(p):
    """Register the arguments."""
    p.add_argument("case", metavar="CASE",
                   help="built-in entry case (rotornet cases) or TOML file; 'default' holds "
                        "FlightCondition.report_default() frozen (needs --duration)")
    p.add_argument("--gains", metavar="FILE",
                   help="gains file (rotornet tune --out); its [schedule] is used if present. "
                        "Without it: no augmentation (open loop)")
    p.add_argument("--disturbance", metavar="KEY=VALUE", action="append", default=[],
                   help="initial error / steady disturbance, repeatable: tilt (default 2 deg), "
                        "rate (0.5 deg/s), moment (0 ft*lbf on the payload), cg-offset (0 ft, "
                        "lateral)")
    from rotornet_ctrl.cli import _case_options as co

    # --cg-height (bare: h/R, as in every analysis command) and --net-tilt
    co.add_vehicle_arguments(p, hub_radius=False, rigid_only=True)
    p.add_argument("--stroke", default="5 deg", help="actuator stroke (bare: deg)")
    p.add_argument("--rate-limit", default="20 deg/s", help="actuator rate limit (bare: deg/s)")
    p.add_argument("--servo-lag", default=None,
                   help="actuator servo time constant (bare: s; default: the gains file's "
                        "servo_lag_s, the servo the design assumes, else 0.02 s)")
    p.add_argument("--gyro-noise", default="0 deg", help="gyro noise per axis, 1 sigma (bare: deg)")
    p.add_argument("--seed", type=int, default=0, help="seed of the gyro noise")
    p.add_argument("--duration", default=None,
                   help="flight time (bare: s; default: to the end of the entry)")
    p.add_argument("--out", metavar="DIR", help="write flight.csv and flight.json here")
    p.add_argument("--plot", action="store_true", help="write flight.png into --out (default .)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def flight_setup(case, net_tilt="rigid", **vehicle_changes):
    """Return (vehicle condition, FlightPath) of a CLI ``CASE``: the case service's
    :func:`rotornet_ctrl.flight_cases.case_flight` (one place with the report)."""
    from rotornet_ctrl.flight_cases import case_flight

    return case_flight(case, net_tilt, **vehicle_changes)


def _parse_disturbance(items):
    from rotornet_ctrl import units as un
    from rotornet_ctrl.flight import Disturbance

    vals = {}
    for item in items:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or key not in _DISTURBANCES:
            raise ValueError(f"--disturbance {item!r}: expected KEY=VALUE with KEY one of "
                             + ", ".join(_DISTURBANCES))
        rep, si, field = _DISTURBANCES[key]
        vals[field] = un.parse_quantity(text.strip(), rep, si, f"--disturbance {key}")
    return Disturbance(**vals)


def _gains(path):
    if path is None:
        return None, "none (open loop)"
    from rotornet_ctrl.augmentation.gains_file import read_gains
    from rotornet_ctrl.augmentation.tuning import GainSchedule

    gains = read_gains(path)  # the fixed set, or the schedule when the file has one
    if isinstance(gains, GainSchedule):
        return gains, f"{path}: schedule on {gains.variable} ({len(gains.points)} nodes)"
    fixed = gains
    return fixed, (f"{path}: |A| = {fixed.gain:.4g}, phase = {math.degrees(fixed.phase):.2f} deg, "
                   f"{fixed.actuator} actuator")


def summary_json(res, case, gains_text):
    """The ``--json`` object."""
    out = dict(res.summary())
    out["case"] = case
    out["gains"] = gains_text
    out["termination"] = res.termination
    out["duration_s"] = float(res.t[-1] - res.t[0])
    out["max_stroke_deg"] = math.degrees(float(max(abs(res.stroke[:, 0]).max(),
                                                   abs(res.stroke[:, 1]).max())))
    out["integrator"] = res.method
    out["notes"] = list(res.notes)
    return out


_COLUMNS = (("t_s", lambda r: r.t), ("payload_tilt_deg", lambda r: r.payload_tilt, True),
            ("hub_tilt_deg", lambda r: r.hub_tilt, True),
            ("net_tilt_deg", lambda r: r.net_tilt, True),
            ("hub_relative_tilt_deg", lambda r: r.hub_relative_tilt, True),
            ("command_x_deg", lambda r: r.command[:, 0], True),
            ("command_y_deg", lambda r: r.command[:, 1], True),
            ("stroke_x_deg", lambda r: r.stroke[:, 0], True),
            ("stroke_y_deg", lambda r: r.stroke[:, 1], True),
            ("stroke_rate_deg_s", lambda r: r.stroke_rate, True),
            ("stroke_saturated", lambda r: r.stroke_saturated.astype(int)),
            ("rate_saturated", lambda r: r.rate_saturated.astype(int)),
            ("spin_rate_rad_s", lambda r: r.spin_rate),
            ("spin_reference_rad_s", lambda r: r.spin_reference),
            ("coning_deg", lambda r: r.coning, True),
            ("dynamic_pressure_Pa", lambda r: r.dynamic_pressure),
            ("speed_m_s", lambda r: r.speed),
            ("deceleration_g", lambda r: r.deceleration / 9.80665),
            ("model_deceleration_g", lambda r: r.model_deceleration / 9.80665),
            ("altitude_m", lambda r: r.altitude))


def _write(res, out_dir, summary):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    cols = []
    for spec in _COLUMNS:
        arr = spec[1](res)
        cols.append([math.degrees(x) for x in arr] if len(spec) > 2 else list(arr))
    from rotornet_ctrl._io import atomic_write

    with atomic_write(out_dir / "flight.csv", newline="") as fh:
        w = csv.writer(fh)
        w.writerow([s[0] for s in _COLUMNS])
        for row in zip(*cols, strict=True):
            w.writerow([f"{x:.9g}" for x in row])
    with atomic_write(out_dir / "flight.json") as fh:
        fh.write(json.dumps(summary, indent=2) + "\n")


def _plot(res, path, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    ax = axes[0]
    for arr, lab in ((res.payload_tilt, "payload"), (res.hub_tilt, "hub"), (res.net_tilt, "net")):
        ax.plot(res.t, [math.degrees(x) for x in arr], label=lab)
    ax.set_ylabel("tilt from the flight path (deg)")
    ax.legend()
    ax = axes[1]
    ax.plot(res.t, [math.degrees(x) for x in res.command[:, 0]], ":", label="command x")
    ax.plot(res.t, [math.degrees(x) for x in res.stroke[:, 0]], label="stroke x")
    ax.plot(res.t, [math.degrees(x) for x in res.stroke[:, 1]], label="stroke y")
    sat = res.stroke_saturated | res.rate_saturated
    if sat.any():
        ax.fill_between(res.t, 0, 1, where=sat, transform=ax.get_xaxis_transform(),
                        color="0.85", label="saturated")
    ax.set_ylabel("actuator (deg)")
    ax.legend(fontsize=8)
    ax = axes[2]
    ax.plot(res.t, res.spin_rate, label="spin")
    ax.plot(res.t, res.spin_reference, "--", label="reference")
    ax.set_ylabel("spin rate (rad/s)")
    ax.set_xlabel("time (s)")
    ax.legend()
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def run(args):
    """Run the command."""
    from rotornet_ctrl import units as un
    from rotornet_ctrl.cli._common import emit_json
    from rotornet_ctrl.flight import ActuatorLimits, GyroModel, fly

    dist = _parse_disturbance(args.disturbance)
    from rotornet_ctrl.cli import _case_options as co

    changes = co.vehicle_changes(args)  # the shared meaning of --cg-height
    lim = dict(stroke=un.parse_quantity(args.stroke, "deg", "rad", "--stroke"),
               rate=un.parse_quantity(args.rate_limit, "deg/s", "rad/s", "--rate-limit"))
    if args.servo_lag is not None:
        lim["time_constant"] = un.parse_quantity(args.servo_lag, "s", "s", "--servo-lag")
    gyro = GyroModel(noise=un.parse_quantity(args.gyro_noise, "deg", "rad", "--gyro-noise"),
                     seed=args.seed)
    duration = None if args.duration is None else un.parse_quantity(args.duration, "s", "s",
                                                                    "--duration")
    if duration is not None and duration <= 0:
        raise ValueError(f"--duration = {args.duration!r} must be > 0 s")
    if args.case == "default" and duration is None:
        raise ValueError("--duration is required with CASE = 'default' (a frozen condition)")
    gains, gains_text = _gains(args.gains)
    limits = ActuatorLimits.for_design(gains, **lim)  # the design's servo unless given
    cond, path = flight_setup(args.case, args.net_tilt, **changes)
    t_end = None
    if duration is not None:
        t_end = path.t_start + duration
        if t_end > path.t_end:
            raise ValueError(f"--duration = {duration:g} s is longer than the flight can last "
                             f"({path.t_end - path.t_start:.1f} s from 1 g)")
    res = fly(cond, path, gains, limits=limits, gyro=gyro, disturbance=dist, t_end=t_end)
    summary = summary_json(res, args.case, gains_text)
    summary["servo_lag_s"] = limits.time_constant
    if args.out:
        _write(res, args.out, summary)
    if args.plot:
        out = Path(args.out or ".")
        out.mkdir(parents=True, exist_ok=True)
        _plot(res, out / "flight.png", f"rotornet fly {args.case}: {gains_text}")
    if args.json:
        emit_json(summary)
        return 0
    s = res.summary()
    print(f"{args.case}: flown {summary['duration_s']:.1f} s ({path.source}); "
          f"augmentation: {gains_text}")
    print(f"  max payload tilt      {s['max_payload_tilt_deg']:9.3f} deg")
    print(f"  max hub tilt          {s['max_hub_tilt_deg']:9.3f} deg")
    print(f"  final payload tilt    {s['final_payload_tilt_deg']:9.3f} deg")
    print(f"  max stroke            {summary['max_stroke_deg']:9.3f} deg "
          f"(limit {math.degrees(limits.stroke):g} deg)")
    print(f"  actuator saturated    {s['actuator_saturated_s']:9.2f} s")
    print(f"  end: {res.termination}")
    for note in res.notes:
        print(f"  note: {note}")
    return 0

"""Spin-control figures (issue 10): Fig 19 with the closed loop, torque history, mass trade.

Report units on the axes (rpm, deg, lb as CR-247 gives the rotor weight); torque in
N m and authority in SI (the report gives none).
"""

import math

import numpy as np

from rotornet_ctrl import units as un

__all__ = ["plot_spin_control_fig19", "plot_spin_trade"]


def plot_spin_control_fig19(constant_margin, spin_decay, closed_loops, max_coning, ax=None,
                            program_torque=None):
    """Fig 19 with closed loops: spin rate, coning and actuator torque against time.

    Parameters
    ----------
    constant_margin : EntryResult
        The constant-margin run.
    spin_decay : EntryResult
        The no-torque spin-decay run (held or coupled).
    closed_loops : sequence of (str, ClosedLoopResult)
        Labelled closed-loop runs.
    max_coning : float
        Coning limit (rad), drawn as a line.
    ax : sequence of 3 matplotlib axes, optional
        Axes to draw into.
    program_torque : ProgramTorque, optional
        The exact constant-margin program's torque, drawn on the torque axes.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig, axes = plt.subplots(3, 1, figsize=(7.0, 7.0), sharex=True)
        fig.suptitle(f"Spin control: {constant_margin.case_name}")
    else:
        axes = list(np.atleast_1d(ax))
        fig = axes[0].figure
    runs = [(constant_margin, "constant margin", None),
            (spin_decay, "spin decay (no torque)", None)]
    runs += [(cl.entry, label, cl) for label, cl in closed_loops]
    for r, label, cl in runs:
        (line,) = axes[0].plot(r.t, r.omega / un.RPM, label=label)
        axes[1].plot(r.t, np.degrees(r.beta_b), label=label, color=line.get_color())
        if cl is not None:
            axes[2].plot(r.t, cl.drive_torque, label=label, color=line.get_color())
    if program_torque is not None:
        axes[2].plot(program_torque.t, program_torque.torque, color="C0", ls=":",
                     label="constant margin, exact program")
    axes[1].axhline(math.degrees(max_coning), color="r", lw=0.8, ls="--")
    axes[0].set_ylabel("spin (rpm)")
    axes[1].set_ylabel("hub coning (deg)")
    axes[2].set_ylabel("actuator torque\n(N m)")
    axes[2].set_xlabel("time (s)")
    axes[0].legend(fontsize=7)
    axes[2].legend(fontsize=7)
    for a in axes:
        a.grid(alpha=0.3)
    return fig


def plot_spin_trade(trade, ax=None):
    """Total mass (rotor + actuator) against actuator authority, and against rotor mass.

    Parameters
    ----------
    trade : SpinTrade
        From ``rotornet_ctrl.guidance.trade.spin_trade``.
    ax : sequence of 2 matplotlib axes, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.0))
        fig.suptitle(f"Spin-control mass trade ({trade.kind})")
    else:
        axes = list(np.atleast_1d(ax))
        fig = axes[0].figure
    lb = un.LBM
    ok = np.isfinite(trade.total_mass)
    ctl = ok & ~trade.no_torque_holds
    order = np.argsort(trade.authority[ctl])
    axes[0].plot(trade.authority[ctl][order], trade.total_mass[ctl][order] / lb, "o-",
                 label="rotor + control")
    if trade.lightest_no_torque is not None:
        axes[0].axhline(trade.lightest_no_torque / lb, color="k", ls="--",
                        label="lightest no-torque rotor")
        axes[1].axhline(trade.lightest_no_torque / lb, color="k", ls="--",
                        label="lightest no-torque rotor")
    axes[0].set_xlabel(f"{trade.authority_name} ({trade.authority_unit})")
    axes[0].set_ylabel("total mass (lb)")
    axes[1].plot(trade.rotor_mass[ok] / lb, trade.total_mass[ok] / lb, "o-",
                 label="rotor + control")
    axes[1].set_xlabel("rotor mass (lb)")
    axes[1].set_ylabel("total mass (lb)")
    for a in axes:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    return fig

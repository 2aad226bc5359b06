"""Closed-loop modes of the augmented vehicle, named and checked two ways.

Used by ``rotornet stability --gains``: the complex closed loop of this package
(roots tracked from zero gain) against the real python-control ``StateSpace`` of
:func:`~rotornet_ctrl.augmentation.plant.augmented_state_space`, with each root
given a full :class:`~rotornet_ctrl.stability.modes.Mode` record.
"""

import dataclasses

import numpy as np
from scipy.optimize import linear_sum_assignment

from rotornet_ctrl.augmentation import loop as al
from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.stability import modes as md
from rotornet_ctrl.stability import naming

__all__ = ["closed_loop_analysis"]


def closed_loop_analysis(cond, gains, net_model=None):
    """Closed-loop modes of a flight condition with the augmentation loop closed.

    Two paths, checked against each other: the complex closed loop of
    :mod:`rotornet_ctrl.augmentation` (roots tracked from zero gain and named by
    :func:`~rotornet_ctrl.augmentation.plant.closed_loop_modes`) and the real
    python-control ``StateSpace`` of
    :func:`~rotornet_ctrl.augmentation.plant.augmented_state_space`.

    Parameters
    ----------
    cond : rotornet_ctrl.dynamics.FlightCondition
        One flight condition (SI).
    gains : rotornet_ctrl.augmentation.loop.AugmentationGains
        The loop (|A| rad/rad, phase rad, k_s N m/rad, c_s N m s/rad, lag s).
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`~rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`, the
        membrane net.
        Net model of the plant (:func:`rotornet_ctrl.augmentation.plant.model_matrices`).

    Returns
    -------
    dict
        ``eigenvalues`` (real-form roots, 1/s, sorted), ``eigenvalues_complex_form``
        (complex-form roots, 1/s, sorted), ``modes`` (tuple of
        :class:`rotornet_ctrl.stability.modes.Mode`, named, with the closed-loop
        shape over the retained coordinates), ``forms_agree`` (largest distance
        between the two root sets, 1/s, the ignorable lateral position's exact
        zeros included) and ``closed_loop`` (the ``ClosedLoopModes``).

    Raises
    ------
    ComputationError
        If the two forms disagree by more than ``1e-6`` of the largest root.
    """
    net_model = ap.resolve_net_model(net_model)
    cl = ap.closed_loop_modes(cond, gains, net_model=net_model)
    ss = ap.augmented_state_space(cond, gains, net_model)
    w_real = np.sort_complex(np.linalg.eigvals(np.asarray(ss.A, dtype=float)))
    w_cl = np.array([m.eigenvalue for m in cl.modes])
    scale = float(np.abs(w_real).max())
    # The real form also holds the ignorable lateral position (exact zero roots,
    # one per plane), which the complex closed loop drops.
    n_zero = len(w_real) - 2 * len(w_cl)
    if n_zero < 0:
        raise ComputationError(f"{len(w_cl)} complex-form roots cannot be half of "
                               f"{len(w_real)} real-form roots")
    both = np.concatenate([w_cl, w_cl.conj(), np.zeros(n_zero)])
    cost = np.abs(w_real[:, None] - both[None, :])
    r, c = linear_sum_assignment(cost)
    agree = float(cost[r, c].max())
    # as in stability.rotornet.analyse: eigenvalues of these matrices are good to
    # ~1e-10 of the largest root; 1e-6 flags a genuine mismatch, never roundoff
    if agree > 1e-6 * scale:
        raise ComputationError(f"real and complex closed loops disagree by {agree:.3g} 1/s")
    # eigenvectors of the complex closed loop at the final gain, for the shapes
    plant = ap.loop_plant(cond, net_model)
    w, vec, names = al.closed_loop_eigenvalues(plant, gains.gain, gains.phase,
                                               gains.ks, gains.cs, gains.gyro_lag, vectors=True,
                                               servo_lag=gains.servo_lag)
    cost = np.abs(w_cl[:, None] - w[None, :])
    r, c = linear_sum_assignment(cost)
    if float(cost[r, c].max()) > 1e-6 * scale:
        raise ComputationError("the tracked closed-loop roots do not match the eigenvalues "
                               "of the closed-loop matrix")
    all_coords = list(plant.state_names[:plant.n // 2])
    coords = [nm for nm in names if nm in all_coords]
    if list(names[:len(coords)]) != coords:
        raise ComputationError(f"closed-loop states {names} do not start with the coordinates")
    mdiag = np.asarray(plant.mass_diag, dtype=float)
    mass = [mdiag[..., all_coords.index(nm)] for nm in coords]
    omega = float(cond.spin_rate)
    recs = [md.mode_record(cl.modes[i].eigenvalue, vec[:, j], coords, omega=omega,
                           mass_diag=mass, complex_form=True, name=cl.modes[i].name)
            for i, j in zip(r, c, strict=True)]
    # as the mode namer does (stability.naming.non_oscillating, one threshold): a
    # non-oscillating root has no whirl direction, whatever the sign of its small Im
    recs = [dataclasses.replace(m, whirl="real") if naming.non_oscillating(m.eigenvalue) else m
            for m in recs]
    order = {n: i for i, n in enumerate(naming.MODE_NAMES)}
    recs.sort(key=lambda m: (order.get(m.name, len(order)), m.frequency_rad_s))
    return {"eigenvalues": w_real, "eigenvalues_complex_form": np.sort_complex(w_cl),
            "modes": tuple(recs), "forms_agree": agree, "closed_loop": cl}

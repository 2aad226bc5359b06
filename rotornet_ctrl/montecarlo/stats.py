"""Statistics of a Monte Carlo run: percentiles, limit violations, convergence, sensitivity.

Physics-free: everything here is computed from the ``(manifest, table)`` pair that
:func:`rotornet_ctrl.montecarlo.store.read_results` returns (the results format
``rotornet-montecarlo/1``, /work/shared MC_CONTRACT: one row per sample, failed rows
included, ``disp_<key>`` columns holding the dispersions read back from the model
that ran, outputs in the units their names carry).  Nothing is re-simulated and no
limit is taken from anywhere but ``manifest["limits"]``.

What is computed, and the choices made:

* **Percentiles** 1/50/99 of each output over the samples that ran (``status ==
  "ok"``), by numpy's default linear interpolation between order statistics
  (Hyndman & Fan 1996, definition 7), each with a distribution-free confidence
  interval from the order statistics (:func:`quantile_interval`).  An interval end
  that the sample cannot bound (the 99th percentile of 20 samples has no upper
  bound at 95 %) is ``None``, not a number.
* **Outcomes.**  Each sample is, for each limit, one of four outcomes: *violated*
  (its output > the limit for a ``"max"`` bound, < for ``"min"``, or its run ended by
  the limit's own event: ``end_kind`` in the limit's optional ``events``), *held*,
  *failed* (the run itself failed; its output does not exist), or *undecided*
  (the run ended but did not compute this output: the hub-stress margin of a
  program without one, stored as a missing value).  Probabilities are over all
  ``n`` samples, so violated + held + failed + undecided = n, and nothing is
  assumed about what a failed or undecided sample would have done.  The
  ``"conservative"`` entry counts every failed and undecided sample as a
  violation: an upper estimate when failures are not independent of the limits.
* **Intervals for a probability**: Clopper-Pearson's exact binomial interval
  (:func:`clopper_pearson`), which never under-covers and is finite-sample valid
  at k = 0 (where a normal approximation gives the empty interval [0, 0]).
* **Convergence with N**: every estimate above recomputed on the first N samples
  (in sample order; the samples are independent, so each prefix is itself a
  Monte Carlo sample) at N = 10, 20, 50, 100, 200, 500, ... and n, with intervals.
* **Sensitivity**: which dispersion drives each limit's violations, by the partial
  rank correlation coefficient (PRCC; :func:`partial_rank_correlation`) of each
  ``disp_`` column with the limit's *exceedance* (output - limit for a ``"max"``
  bound, limit - output for ``"min"``: positive is violated).  Why these choices:
  rank correlations need no model of the response, only monotonicity, and are
  unchanged by any monotone transformation of an input or the output; the
  exceedance is used rather than the 0/1 violation indicator because the
  indicator is a monotone step function of the exceedance (so the same ranking
  in the limit of many violations) but carries almost no information when
  violations are rare and none when there are none, which is the usual case for
  a good design; and the partial correlation removes the share of the output's
  rank variance explained by the other dispersions, so that a secondary driver
  is not hidden under a dominant one (for ``y = 10 a + b``, a and b independent
  normal, Spearman's coefficient of ``b`` is about 0.1, its PRCC 0.84).  The plain
  Spearman coefficient with the exceedance and with the violation indicator
  (this one only when there are both violated and held samples) are reported
  beside it.  Rank correlations
  miss a non-monotone dependence (an output driven by ``|x|``); the scatter plots
  of :mod:`rotornet_ctrl.plots.montecarlo` show it.  Failed samples are their
  own target: the correlation of each dispersion with the failed indicator.

References
----------
C. J. Clopper and E. S. Pearson, "The use of confidence or fiducial limits
illustrated in the case of the binomial", Biometrika 26(4), 404-413 (1934),
doi:10.1093/biomet/26.4.404.
W. J. Conover, *Practical Nonparametric Statistics*, 3rd ed., Wiley (1999),
sec. 3.2 (confidence interval for a quantile from the order statistics).
R. J. Hyndman and Y. Fan, "Sample quantiles in statistical packages", The
American Statistician 50(4), 361-365 (1996), doi:10.1080/00031305.1996.10473566.
S. Marino, I. B. Hogue, C. J. Ray and D. E. Kirschner, "A methodology for
performing global uncertainty and sensitivity analysis in systems biology",
J. Theor. Biol. 254(1), 178-196 (2008), doi:10.1016/j.jtbi.2008.04.011 (PRCC and
its t test, eq. 9-10 there).
"""

import dataclasses
import math

import numpy as np

from rotornet_ctrl import _validate as v

__all__ = ["OUTPUTS", "STABILITY_OUTPUTS", "PERCENTILES", "DEFAULT_CONFIDENCE", "CONSTANT_RTOL",
           "clopper_pearson", "quantile_interval", "convergence_steps",
           "partial_rank_correlation", "percentiles", "violations", "failures",
           "convergence", "sensitivity", "summarize_results", "MonteCarloSummary"]

#: Outputs every results table carries (MC_CONTRACT), in the order they are reported;
#: the names carry their units.  ``min_margin`` may be NaN throughout (a program with
#: no hub-stress margin); the three ``final_`` outputs and ``end_kind`` are the end state.
OUTPUTS = ("max_deceleration_g", "max_temperature_degF", "max_coning_deg", "min_margin",
           "spin_impulse_N_m_s", "propellant_kg", "final_time_s", "final_altitude_m",
           "final_speed_m_s")
#: Outputs present with the frozen-time stability check.
STABILITY_OUTPUTS = ("max_growth_rate_1_s", "worst_damping")
#: The percentiles reported (percent).
PERCENTILES = (1.0, 50.0, 99.0)
#: Confidence level of every interval unless asked otherwise.
DEFAULT_CONFIDENCE = 0.95

_REQUIRED = ("sample", "status", "reason", *OUTPUTS, "end_kind")
_STATUSES = ("ok", "failed")
_BOUNDS = ("max", "min")
#: Reasons of failed samples listed one by one; the rest are counted together.
MAX_REASONS = 20


def _pkey(q):
    return f"p{q:g}"


def _check_confidence(confidence):
    if isinstance(confidence, bool) or not isinstance(confidence, (int, float, np.floating)) \
            or not (0.0 < float(confidence) < 1.0):
        raise ValueError(f"confidence = {confidence!r} must be a number strictly between 0 "
                         "and 1 (0.95 for 95 %)")
    return float(confidence)


def clopper_pearson(k, n, confidence=DEFAULT_CONFIDENCE):
    """Clopper-Pearson (exact) confidence interval of a binomial probability.

    With ``alpha = 1 - confidence``, the interval is the set of p for which
    neither tail probability of observing k is below ``alpha / 2``, which is
    (Clopper & Pearson 1934; the beta form by the binomial-beta identity)::

        low  = B(alpha/2;     k,     n - k + 1)    (0 when k = 0)
        high = B(1 - alpha/2; k + 1, n - k)        (1 when k = n)

    where ``B(q; a, b)`` is the q-quantile of the beta distribution.  At k = 0 this
    is ``high = 1 - (alpha/2)**(1/n)``, at k = n ``low = (alpha/2)**(1/n)``.

    Parameters
    ----------
    k : int
        Number of events (0 <= k <= n).
    n : int
        Number of trials (>= 1).
    confidence : float, optional
        Two-sided confidence level, 0 < confidence < 1 (default 0.95).

    Returns
    -------
    (float, float)
        Lower and upper bound of the probability (dimensionless, in [0, 1]).

    Raises
    ------
    ValueError
        If ``k``, ``n`` or ``confidence`` is out of range.

    Examples
    --------
    >>> lo, hi = clopper_pearson(0, 20)
    >>> lo, round(hi, 4), round(1 - 0.025 ** (1 / 20), 4)
    (0.0, 0.1684, 0.1684)
    """
    from scipy.stats import beta

    n = v.check_int_at_least("n", n, 1)
    k = v.check_int_at_least("k", k, 0)
    if k > n:
        raise ValueError(f"k = {k} must be <= n = {n}")
    alpha = 1.0 - _check_confidence(confidence)
    lo = 0.0 if k == 0 else float(beta.ppf(alpha / 2.0, k, n - k + 1))
    hi = 1.0 if k == n else float(beta.ppf(1.0 - alpha / 2.0, k + 1, n - k))
    return lo, hi


def quantile_interval(values, percentile, confidence=DEFAULT_CONFIDENCE):
    """Distribution-free confidence interval of a percentile from the order statistics.

    For a continuous distribution the number of the n sample values below its
    q-quantile is binomial(n, q), so ``P(x_(r) <= xi_q <= x_(s)) = F(s - 1) - F(r - 1)``
    with F that binomial's CDF (Conover 1999, sec. 3.2).  The interval takes the
    largest r with ``F(r - 1) <= alpha/2`` and the smallest s with
    ``1 - F(s - 1) <= alpha/2``, so its coverage is at least ``confidence``; an
    end that needs an order statistic beyond the sample (r < 1 or s > n) is
    ``None``: the sample does not bound the percentile on that side.

    Parameters
    ----------
    values : array_like of float
        The sample (any order; finite values only, at least one).
    percentile : float
        The percentile (percent, 0 < percentile < 100).
    confidence : float, optional
        Two-sided confidence level (default 0.95).

    Returns
    -------
    (float or None, float or None)
        The interval, in the units of ``values``.

    Examples
    --------
    >>> quantile_interval(range(1, 11), 50.0)  # n = 10: (x_(2), x_(9)), coverage 97.9 %
    (2.0, 9.0)
    """
    from scipy.stats import binom

    x = np.sort(np.asarray(values, dtype=float).ravel())
    if x.size == 0 or not np.isfinite(x).all():
        raise ValueError(f"values: need at least one value, all finite (got {x.size} values)")
    if not (0.0 < float(percentile) < 100.0):
        raise ValueError(f"percentile = {percentile!r} must lie strictly between 0 and 100")
    alpha = 1.0 - _check_confidence(confidence)
    n, q = x.size, float(percentile) / 100.0
    j = np.arange(n)
    # r - 1 runs over 0..n-1: F(r - 1) <= alpha/2; the CDF rises, so r = how many do
    r = int(np.count_nonzero(binom.cdf(j, n, q) <= alpha / 2.0))
    # s - 1 over 0..n-1 with P(B > s - 1) <= alpha/2 (the survival function, accurate near 1)
    ok = np.flatnonzero(binom.sf(j, n, q) <= alpha / 2.0)
    lo = float(x[r - 1]) if r >= 1 else None
    hi = float(x[ok[0]]) if ok.size else None
    return lo, hi


def convergence_steps(n):
    """Sample counts of the convergence table: 10, 20, 50, 100, 200, 500, ... below n, and n.

    Parameters
    ----------
    n : int
        Number of samples (>= 1).

    Examples
    --------
    >>> convergence_steps(1000), convergence_steps(35), convergence_steps(7)
    ([10, 20, 50, 100, 200, 500, 1000], [10, 20, 35], [7])
    """
    n = v.check_int_at_least("n", n, 1)
    steps, decade = [], 10
    while True:
        for m in (1, 2, 5):
            if m * decade >= n:
                return steps + [n]
            steps.append(m * decade)
        decade *= 10


def _t_p_value(r, df):
    """Two-sided p-value of a correlation r on df degrees of freedom (Student t)."""
    from scipy.stats import t as student_t

    if 1.0 - r * r <= 0.0:
        return 0.0
    tstat = r * math.sqrt(df / (1.0 - r * r))
    return float(2.0 * student_t.sf(abs(tstat), df))


def partial_rank_correlation(x, y):
    """Partial rank correlation coefficient (PRCC) of each column of ``x`` with ``y``.

    Every column and ``y`` are replaced by their ranks (ties by average rank);
    for column j, the linear effect of the other columns' ranks (and a constant)
    is removed from rank(x_j) and from rank(y) by least squares, and the PRCC is
    the Pearson correlation of the two residuals (Marino et al. 2008).  Its
    p-value is the two-sided t test of a partial correlation,
    ``t = r sqrt(df / (1 - r^2))`` with ``df = n - 2 - (p - 1)`` (p columns).

    Parameters
    ----------
    x : array_like, shape (n, p)
        Inputs (any units: only ranks matter); finite, no constant column.
    y : array_like, shape (n,)
        Output (any units); finite.

    Returns
    -------
    rho : ndarray, shape (p,)
        PRCC of each column (dimensionless, -1..1); NaN where it is undefined (a
        column, or ``y``, fully explained by the other columns' ranks).
    p_value : ndarray, shape (p,)
        Two-sided p-values (NaN where rho is).

    Raises
    ------
    ValueError
        Shapes that do not match, non-finite values, a constant column, or fewer
        than p + 2 rows (no degree of freedom left).

    Examples
    --------
    >>> rng = np.random.default_rng(1)
    >>> a, b = rng.normal(size=(2, 200))
    >>> rho, p = partial_rank_correlation(np.column_stack([a, b]), 10 * a + b)
    >>> [round(float(r), 2) for r in rho]  # Spearman's coefficient of b alone is 0.09 here
    [1.0, 0.84]
    >>> bool(p[1] < 1e-6)
    True
    """
    from scipy.stats import rankdata

    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.ndim != 2 or y.ndim != 1 or x.shape[0] != y.shape[0]:
        raise ValueError(f"x, y: need x of shape (n, p) and y of shape (n,); got {x.shape} "
                         f"and {y.shape}")
    n, p = x.shape
    if not (np.isfinite(x).all() and np.isfinite(y).all()):
        raise ValueError("x, y: every value must be finite")
    if p == 0:
        return np.zeros(0), np.zeros(0)
    df = n - 2 - (p - 1)
    if df < 1:
        raise ValueError(f"x: {n} rows leave no degree of freedom for the partial correlation "
                         f"of {p} columns (need at least {p + 2})")
    rx = rankdata(x, axis=0)
    ry = rankdata(y)
    spread = np.ptp(rx, axis=0)
    if (spread == 0.0).any():
        j = int(np.flatnonzero(spread == 0.0)[0])
        raise ValueError(f"x: column {j} is constant (a rank correlation is undefined)")
    # The residuals' inner products are Schur complements of the Gram matrix of the
    # centred ranks (the constant regressor is the centring): for column j with the
    # others Z, S_ab = G_ab - G_aZ G_ZZ^+ G_Zb.  One n x (p+1) product instead of 2p
    # least-squares fits of n rows; equal to the explicit residual regression (a test
    # compares the two, and the partial correlation from the inverse correlation matrix).
    r_all = np.column_stack([rx, ry])
    r_all = r_all - r_all.mean(axis=0)
    g = r_all.T @ r_all
    rho, pval = np.full(p, np.nan), np.full(p, np.nan)
    for j in range(p):
        z = [i for i in range(p) if i != j]
        ab = [j, p]
        if z:
            coef, *_ = np.linalg.lstsq(g[np.ix_(z, z)], g[np.ix_(z, ab)], rcond=None)
            s_ab = g[np.ix_(ab, ab)] - g[np.ix_(ab, z)] @ coef
        else:
            s_ab = g[np.ix_(ab, ab)]
        sxx, syy, sxy = s_ab[0, 0], s_ab[1, 1], s_ab[0, 1]
        # a residual at rounding level: that variable's ranks are a linear function of
        # the others' (relative to its own spread), and the partial correlation is 0/0
        if sxx <= 1e-9 * g[j, j] or syy <= 1e-9 * g[p, p]:
            continue
        r = float(np.clip(sxy / math.sqrt(sxx * syy), -1.0, 1.0))
        rho[j], pval[j] = r, _t_p_value(r, df)
    return rho, pval


# --- the table -------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class _Run:
    """The validated columns of one results table (numpy arrays, sample order)."""

    sample: np.ndarray
    ok: np.ndarray            # bool per row
    reason: np.ndarray        # object
    end_kind: np.ndarray      # object
    outputs: dict             # column -> float array (NaN where not computed)
    disp: dict                # disp_ column -> float array
    limits: dict              # name -> dict(column, bound, value, units, source)
    units: dict               # column -> units text

    @property
    def n(self):
        return int(self.sample.size)

    def head(self, m):
        """Return the run of the first m samples."""
        return dataclasses.replace(
            self, sample=self.sample[:m], ok=self.ok[:m], reason=self.reason[:m],
            end_kind=self.end_kind[:m], outputs={k: v[:m] for k, v in self.outputs.items()},
            disp={k: v[:m] for k, v in self.disp.items()})


def _column(table, name):
    col = table.column(name)
    return col.to_numpy() if hasattr(col, "to_numpy") else np.asarray(col)


def _float_column(table, name):
    import pyarrow as pa

    typ = table.schema.field(name).type
    if not (pa.types.is_floating(typ) or pa.types.is_integer(typ)):
        raise ValueError(f"table: column {name!r} has type {typ}, not a number")
    return np.asarray(table.column(name).to_numpy(), dtype=float)


def _text_column(table, name):
    col = table.column(name).to_numpy(zero_copy_only=False)
    return np.array(["" if c is None else str(c) for c in col], dtype=object)


def _limits(manifest, columns):
    raw = manifest.get("limits")
    if not isinstance(raw, dict):
        raise ValueError(f"manifest: 'limits' = {raw!r:.60} must be a table of limits "
                         "(limit name -> column, bound, value, units, source)")
    out = {}
    for name, spec in raw.items():
        where = f"manifest limits.{name}"
        if not isinstance(spec, dict):
            raise ValueError(f"{where} = {spec!r:.60} must be a table (column, bound, value)")
        col, bound, value = spec.get("column"), spec.get("bound"), spec.get("value")
        if not isinstance(col, str) or col not in columns:
            raise ValueError(f"{where}.column = {col!r:.60} is not a column of the table")
        if col in ("sample", "status", "reason", "end_kind") or col.startswith("disp_"):
            raise ValueError(f"{where}.column = {col!r} is not an output")
        if bound not in _BOUNDS:
            raise ValueError(f"{where}.bound = {bound!r:.60} must be 'max' or 'min'")
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or not math.isfinite(value):
            raise ValueError(f"{where}.value = {value!r:.60} must be a finite number")
        events = spec.get("events", [])
        if not isinstance(events, (list, tuple)) or not all(isinstance(e, str) for e in events):
            raise ValueError(f"{where}.events = {events!r:.60} must be a list of end kinds")
        out[str(name)] = {"column": col, "bound": bound, "value": float(value),
                          "units": str(spec.get("units", "")),
                          "source": str(spec.get("source", "")), "events": tuple(events)}
    return out


def _load(manifest, table):
    """Check the (manifest, table) pair against the results format; return a _Run."""
    if not isinstance(manifest, dict):
        raise ValueError(f"manifest: {type(manifest).__name__} given, a dict is needed "
                         "(read_results returns it)")
    if not hasattr(table, "column_names") or not hasattr(table, "schema"):
        raise ValueError(f"table: {type(table).__name__} given, a pyarrow.Table is needed")
    names = list(table.column_names)
    missing = [c for c in _REQUIRED if c not in names]
    if missing:
        raise ValueError(f"table: column(s) {', '.join(missing)} missing (the results format "
                         f"rotornet-montecarlo/1 has {', '.join(_REQUIRED)})")
    if table.num_rows == 0:
        raise ValueError("table: no samples")
    sample = np.asarray(_column(table, "sample"))
    if sample.dtype.kind not in "iu":
        raise ValueError(f"table: column 'sample' has type {sample.dtype}, not an integer")
    if sample.size > 1 and not (np.diff(sample) > 0).all():
        i = int(np.flatnonzero(np.diff(sample) <= 0)[0])
        raise ValueError(f"table: samples not in increasing order without repeats "
                         f"(sample {sample[i + 1]} after {sample[i]})")
    n_manifest = manifest.get("n")
    if n_manifest is not None and n_manifest != sample.size:
        raise ValueError(f"table: {sample.size} samples, but the manifest says n = "
                         f"{n_manifest!r:.40} (an incomplete run?)")
    status = _text_column(table, "status")
    bad = [s for s in status if s not in _STATUSES]
    if bad:
        raise ValueError(f"table: status {bad[0]!r:.40} is not 'ok' or 'failed'")
    ok = status == "ok"
    limits = _limits(manifest, names)
    out_names = [c for c in (*OUTPUTS, *STABILITY_OUTPUTS) if c in names]
    out_names += [lim["column"] for lim in limits.values() if lim["column"] not in out_names]
    outputs = {c: _float_column(table, c) for c in out_names}
    disp = {c: _float_column(table, c) for c in names if c.startswith("disp_")}
    units = manifest.get("columns") if isinstance(manifest.get("columns"), dict) else {}
    return _Run(sample=sample, ok=ok, reason=_text_column(table, "reason"),
                end_kind=_text_column(table, "end_kind"), outputs=outputs, disp=disp,
                limits=limits, units={k: str(v) for k, v in units.items()})


# --- the estimates ---------------------------------------------------------------------


def _percentiles(run, confidence):
    out = {}
    for col, y in run.outputs.items():
        vals = y[run.ok & np.isfinite(y)]
        entry = {"units": run.units.get(col, ""), "n": int(vals.size)}
        ci = {}
        for q in PERCENTILES:
            if vals.size:
                entry[_pkey(q)] = float(np.percentile(vals, q))
                ci[_pkey(q)] = list(quantile_interval(vals, q, confidence))
            else:
                entry[_pkey(q)] = None
                ci[_pkey(q)] = [None, None]
        entry["ci"] = ci
        out[col] = entry
    return out


def _proportion(k, n, confidence):
    lo, hi = clopper_pearson(k, n, confidence)
    return {"count": int(k), "n": int(n), "probability": k / n, "ci_low": lo, "ci_high": hi,
            "confidence": confidence}


def _outcomes(run, lim):
    """Boolean masks (violated, undecided) of one limit; held and failed are the rest."""
    y = run.outputs[lim["column"]]
    known = np.isfinite(y)
    with np.errstate(invalid="ignore"):
        past = y > lim["value"] if lim["bound"] == "max" else y < lim["value"]
    # a run the limit's own event ended (end_kind in the limit's "events": coning past
    # the shock-detachment limit stops the run at the crossing, where the output equals
    # the limit to the root tolerance) violated it, whatever its last digit says
    hit = np.isin(run.end_kind.astype(str), list(lim.get("events", ())))
    return run.ok & ((known & past) | hit), run.ok & ~known & ~hit


def _entry(violated, undecided, run, confidence):
    k, u = int(np.count_nonzero(violated)), int(np.count_nonzero(undecided))
    n_failed = int(np.count_nonzero(~run.ok))
    entry = _proportion(k, run.n, confidence)
    entry.update(held=run.n - k - n_failed - u, failed=n_failed, undecided=u,
                 conservative=_proportion(k + n_failed + u, run.n, confidence))
    return entry


def _violations(run, confidence):
    out = {}
    for name, lim in run.limits.items():
        entry = dict(lim)
        entry.update(_entry(*_outcomes(run, lim), run, confidence))
        out[name] = entry
    return out


def _any_violation(run, confidence):
    # violated: past at least one limit; undecided: past none, but some limit not computed
    any_v = np.zeros(run.n, dtype=bool)
    any_u = np.zeros(run.n, dtype=bool)
    for lim in run.limits.values():
        v, u = _outcomes(run, lim)
        any_v |= v
        any_u |= u
    entry = {"limits": list(run.limits)}
    entry.update(_entry(any_v, any_u & ~any_v, run, confidence))
    return entry


def _failures(run, confidence):
    failed = ~run.ok
    entry = _proportion(int(np.count_nonzero(failed)), run.n, confidence)
    groups = {}
    for s, why in zip(run.sample[failed], run.reason[failed], strict=True):
        g = groups.setdefault(why, [0, int(s)])
        g[0] += 1
    ranked = sorted(groups.items(), key=lambda kv: (-kv[1][0], kv[1][1]))
    entry["reasons"] = [{"reason": why, "count": c, "first_sample": s}
                        for why, (c, s) in ranked[:MAX_REASONS]]
    entry["reasons_not_listed"] = sum(c for _, (c, _s) in ranked[MAX_REASONS:])
    return entry


def _end_states(run):
    kinds, counts = np.unique(run.end_kind[run.ok].astype(str), return_counts=True)
    order = sorted(zip(kinds, counts, strict=True), key=lambda kc: (-kc[1], kc[0]))
    return {str(k): int(c) for k, c in order}


def _convergence(run, confidence):
    steps = convergence_steps(run.n)
    conv = {"n": steps, "violations": {}, "any_violation": {}, "failed": {},
            "percentiles": {}}

    def series(target, key, entry):
        d = target.setdefault(key, {})
        for f in ("count", "probability", "ci_low", "ci_high"):
            d.setdefault(f, []).append(entry[f])

    for m in steps:
        head = run.head(m)
        for name, entry in _violations(head, confidence).items():
            series(conv["violations"], name, entry)
        anyv = _any_violation(head, confidence)
        for f in ("count", "probability", "ci_low", "ci_high"):
            conv["any_violation"].setdefault(f, []).append(anyv[f])
        fail = _proportion(int(np.count_nonzero(~head.ok)), m, confidence)
        for f in ("count", "probability", "ci_low", "ci_high"):
            conv["failed"].setdefault(f, []).append(fail[f])
        for col, entry in _percentiles(head, confidence).items():
            d = conv["percentiles"].setdefault(col, {"n": []})
            d["n"].append(entry["n"])
            for q in PERCENTILES:
                k = _pkey(q)
                p = d.setdefault(k, {"value": [], "ci_low": [], "ci_high": []})
                p["value"].append(entry[k])
                p["ci_low"].append(entry["ci"][k][0])
                p["ci_high"].append(entry["ci"][k][1])
    return conv


def _spearman(x, y):
    from scipy.stats import spearmanr

    res = spearmanr(x, y)
    return float(res.statistic), float(res.pvalue)


#: Spread of a target, relative to its magnitude, at or below which it is taken as
#: constant: rounding and event-location noise of outputs that do not depend on the
#: dispersions (the fixed coning of a constant-C_D program varies by ~1e-13 relative
#: between samples), far below any integrator tolerance a case uses (rtol >= 1e-10).
CONSTANT_RTOL = 1e-9


def _rank_drivers(run, rows, target, what, scale=1.0):
    """Rank the disp_ columns by their rank correlation with ``target`` on ``rows``.

    Returns ``(entry, x, use)``: the JSON entry, the varied dispersions' values on
    the rows used and the boolean mask of those rows (``rows`` less any row with a
    non-finite dispersion, counted in ``rows_dropped``).  A target whose spread is
    at most ``CONSTANT_RTOL * scale`` is constant: its ranks would be rounding noise.
    """
    cols = list(run.disp)
    finite = np.ones(run.n, dtype=bool)
    for c in cols:
        finite &= np.isfinite(run.disp[c])
    use = rows & finite
    x = {c: run.disp[c][use] for c in cols}
    constant = [c for c in cols if x[c].size == 0 or np.ptp(x[c]) == 0.0]
    varied = [c for c in cols if c not in constant]
    x = {c: x[c] for c in varied}
    y = target[use]
    n = int(y.size)
    entry = {"target": what, "n": n, "rows_dropped": int(np.count_nonzero(rows & ~finite)),
             "method": "prcc", "ranking": [], "constant": constant, "note": None}
    if n < 3 or not varied:
        entry["note"] = (f"{n} samples with a value of the {what}: fewer than 3 to rank"
                         if n < 3 else "no dispersion varies")
        return entry, x, use
    if np.ptp(y) <= CONSTANT_RTOL * scale:
        entry["note"] = (f"the {what} is the same in every sample (to {CONSTANT_RTOL:g} "
                         "relative): nothing to rank")
        return entry, x, use
    if n >= len(varied) + 2:
        prcc, prcc_p = partial_rank_correlation(np.column_stack([x[c] for c in varied]), y)
    else:
        prcc = prcc_p = np.full(len(varied), np.nan)
        entry["method"] = "spearman"
        entry["note"] = (f"{n} samples are too few for the partial correlation of "
                         f"{len(varied)} dispersions (need {len(varied) + 2}); ranked by "
                         "Spearman's coefficient")
    ranking = []
    for j, c in enumerate(varied):
        rs, ps = _spearman(x[c], y)
        ranking.append({"dispersion": c,
                        "prcc": None if math.isnan(prcc[j]) else float(prcc[j]),
                        "prcc_p_value": None if math.isnan(prcc_p[j]) else float(prcc_p[j]),
                        "spearman": rs, "spearman_p_value": ps})

    def order(r):
        main = r["prcc"] if entry["method"] == "prcc" else r["spearman"]
        return (main is None, -abs(main) if main is not None else 0.0, -abs(r["spearman"]),
                r["dispersion"])

    entry["ranking"] = sorted(ranking, key=order)
    return entry, x, use


def _sensitivity(run):
    out = {"method": "prcc", "limits": {}, "failed": None}
    for name, lim in run.limits.items():
        y = run.outputs[lim["column"]]
        with np.errstate(invalid="ignore"):
            exceed = y - lim["value"] if lim["bound"] == "max" else lim["value"] - y
        what = (f"exceedance of {lim['column']} past its {lim['bound']} {lim['value']:g} "
                f"{lim['units']}").rstrip()
        # the samples that ran and computed the output (undecided ones have no exceedance)
        rows = run.ok & np.isfinite(y)
        scale = max(abs(lim["value"]), float(np.abs(y[rows]).max()) if rows.any() else 0.0)
        entry, x, use = _rank_drivers(run, rows, exceed, what, scale=scale)
        ind = exceed[use] > 0.0
        entry["violated"] = int(np.count_nonzero(ind))
        both = 0 < entry["violated"] < ind.size
        for r in entry["ranking"]:
            if both:
                r["indicator_spearman"], r["indicator_p_value"] = _spearman(
                    x[r["dispersion"]], ind.astype(float))
            else:
                r["indicator_spearman"] = r["indicator_p_value"] = None
        out["limits"][name] = entry
    failed = (~run.ok).astype(float)
    entry, _x, use = _rank_drivers(run, np.ones(run.n, dtype=bool), failed,
                                   "failed indicator")
    entry["failed"] = int(np.count_nonzero(failed[use]))
    out["failed"] = entry
    return out


# --- public entry points ---------------------------------------------------------------


def percentiles(manifest, table, confidence=DEFAULT_CONFIDENCE):
    """Percentiles 1/50/99 of every output over the samples that ran.

    Parameters
    ----------
    manifest : dict
        The run's manifest (``read_results``).
    table : pyarrow.Table
        The run's results table.
    confidence : float, optional
        Level of the order-statistic intervals (default 0.95).

    Returns
    -------
    dict
        ``{output: {"units", "n", "p1", "p50", "p99", "ci": {"p1": [low, high], ...}}}``
        in the output's own units (its name says which, e.g. ``max_temperature_degF``);
        ``n`` is the number of finite values; an estimate or bound the data cannot
        give is None.
    """
    return _percentiles(_load(manifest, table), _check_confidence(confidence))


def violations(manifest, table, confidence=DEFAULT_CONFIDENCE):
    """Probability of violating each limit of ``manifest["limits"]``, with its interval.

    Parameters
    ----------
    manifest, table, confidence
        As for :func:`percentiles`.

    Returns
    -------
    dict
        ``{limit: {"column", "bound", "value", "units", "source", "count", "n",
        "probability", "ci_low", "ci_high", "confidence", "held", "failed",
        "undecided", "conservative"}}``: ``count`` samples ran and violated the limit
        out of all ``n``, ``held`` ran and did not, ``failed`` did not run,
        ``undecided`` ran without computing the limited output (a missing value);
        ``probability`` = count / n with its Clopper-Pearson interval;
        ``conservative`` is the same with every failed and undecided sample counted
        as a violation.
    """
    return _violations(_load(manifest, table), _check_confidence(confidence))


def failures(manifest, table, confidence=DEFAULT_CONFIDENCE):
    """Failed samples as an outcome of their own: fraction, interval, reasons.

    Returns
    -------
    dict
        ``{"count", "n", "probability", "ci_low", "ci_high", "confidence", "reasons":
        [{"reason", "count", "first_sample"}, ...], "reasons_not_listed"}`` (the
        :data:`MAX_REASONS` most frequent reasons; the count of the others).
    """
    return _failures(_load(manifest, table), _check_confidence(confidence))


def convergence(manifest, table, confidence=DEFAULT_CONFIDENCE):
    """Every estimate recomputed on the first N samples, N from :func:`convergence_steps`.

    Returns
    -------
    dict
        ``{"n": [N...], "violations": {limit: {"count", "probability", "ci_low",
        "ci_high"}}, "any_violation": {...}, "failed": {...}, "percentiles": {output:
        {"n": [...], "p1": {"value", "ci_low", "ci_high"}, ...}}}``, each a list over N.
    """
    return _convergence(_load(manifest, table), _check_confidence(confidence))


def sensitivity(manifest, table):
    """Rank the dispersions by how strongly they drive each limit's exceedance and failures.

    See the module docstring for the method (PRCC of each ``disp_`` column with the
    exceedance ``output - limit`` (max) or ``limit - output`` (min), on the samples
    that ran) and why.

    Returns
    -------
    dict
        ``{"method": "prcc", "limits": {limit: entry}, "failed": entry}``, each
        entry ``{"target", "n", "rows_dropped", "method", "violated" (``"failed"`` for
        the failed entry), "ranking": [{"dispersion", "prcc", "prcc_p_value",
        "spearman", "spearman_p_value", "indicator_spearman", "indicator_p_value"},
        ...], "constant", "note"}`` with the
        ranking ordered by |PRCC| (largest first).  A positive coefficient: a larger
        value of the dispersion pushes the output towards or past its limit (for
        ``failed``: makes failure more likely).  ``constant`` lists the dispersions
        that did not vary (not ranked); ``rows_dropped`` counts rows left out for a
        non-finite dispersion; ``method`` is ``"spearman"`` where too few samples
        leave no degree of freedom for PRCC; ``note`` says why a ranking is short
        or empty.  The indicator fields are None unless some samples violated the
        limit and some held.
    """
    return _sensitivity(_load(manifest, table))


@dataclasses.dataclass(frozen=True)
class MonteCarloSummary:
    """Statistics of one Monte Carlo run (:func:`summarize_results`).

    Attributes
    ----------
    manifest : dict
        The run's manifest, as read.
    table : pyarrow.Table
        The run's results table, as read (the figures draw from it).
    confidence : float
        Level of every interval.
    n, n_ok, n_failed : int
        Samples in all, that ran, that failed.
    percentiles : dict
        :func:`percentiles`.
    end_states : dict
        ``{end_kind: count}`` over the samples that ran, most frequent first.
    violations : dict
        :func:`violations`.
    any_violation : dict
        The same for "at least one limit violated" (``"limits"`` names them).
    failed : dict
        :func:`failures`.
    convergence : dict
        :func:`convergence`.
    sensitivity : dict
        :func:`sensitivity`.
    """

    manifest: dict
    table: object
    confidence: float
    n: int
    n_ok: int
    n_failed: int
    percentiles: dict
    end_states: dict
    violations: dict
    any_violation: dict
    failed: dict
    convergence: dict
    sensitivity: dict

    def to_dict(self):
        """Return the statistics as one JSON-ready dict (the table itself left out)."""
        case = self.manifest.get("case") if isinstance(self.manifest.get("case"), dict) else {}
        return {"case": case.get("name"), "seed": self.manifest.get("seed"), "n": self.n,
                "n_ok": self.n_ok, "n_failed": self.n_failed, "confidence": self.confidence,
                "percentiles": self.percentiles, "end_states": self.end_states,
                "violations": self.violations, "any_violation": self.any_violation,
                "failed": self.failed, "convergence": self.convergence,
                "sensitivity": self.sensitivity}

    def plot(self, kind="histograms", ax=None):
        """Draw one figure of :mod:`rotornet_ctrl.plots.montecarlo`.

        Parameters
        ----------
        kind : {"histograms", "scatter", "convergence"}
            Which figure.
        ax : sequence of matplotlib Axes, optional
            Axes to draw into (default: a new figure).
        """
        from rotornet_ctrl.plots import montecarlo as mcplots

        return mcplots.plot(self, kind, ax=ax)


def summarize_results(manifest, table, confidence=DEFAULT_CONFIDENCE):
    """All the statistics of a Monte Carlo run, from its manifest and results table.

    Parameters
    ----------
    manifest : dict
        The manifest (:func:`rotornet_ctrl.montecarlo.store.read_results`): its
        ``"limits"`` define the violations, its ``"columns"`` the units.
    table : pyarrow.Table
        The results table, one row per sample, failed samples included.
    confidence : float, optional
        Two-sided level of every interval, 0 < confidence < 1 (default 0.95).

    Returns
    -------
    MonteCarloSummary

    Raises
    ------
    ValueError
        A table or manifest that does not follow the results format (a missing
        column, a bad limit, samples out of order, a row count that disagrees
        with the manifest's ``n``).
    """
    confidence = _check_confidence(confidence)
    run = _load(manifest, table)
    return MonteCarloSummary(
        manifest=manifest, table=table, confidence=confidence, n=run.n,
        n_ok=int(np.count_nonzero(run.ok)), n_failed=int(np.count_nonzero(~run.ok)),
        percentiles=_percentiles(run, confidence), end_states=_end_states(run),
        violations=_violations(run, confidence), any_violation=_any_violation(run, confidence),
        failed=_failures(run, confidence), convergence=_convergence(run, confidence),
        sensitivity=_sensitivity(run))

"""The crossing kernel: branches of a growth rate over a monotone parameter, their onsets and crossings.

Private, shared by every flutter route: the eigenvalues of the blade-row StateSpace models against
u_bar (``rotor_ss.flutter.find_flutter``, ``rotor_ss.mistuning.flutter_sweep``) and the roots of the
flutter determinant against the reduced frequency k (``rotor_ss._determinant``, the k method of report
001 and of the thesis's (B4)).

The rule (docs/theory.md (K1)). Every case (a rotor, or a rotor and an interblade phase angle) has m
roots at each value of a monotone parameter x (u_bar, or k). The roots are sorted into continuous
branches; a branch is unstable where its growth rate g > 0 (Re p for an eigenvalue, Im lam for a root
of the flutter determinant). A *crossing* is a zero of g on a branch; it is an *onset* when the branch
is unstable on the side of the higher speed (the flow speed u_bar, which is x itself or, for the k
method, 1 / (k Re lam)), a *restabilization* otherwise. The flutter point of a case is its lowest-speed
onset on any branch. A branch unstable already at the lowest speed of the scan is reported
(``unstable_at_start``) but hides no later onset of itself or of any other branch.

A coarse grid must not pick the wrong branch or miss an instability between two of its points. Every
interval of the grid where something may happen is refined adaptively before a crossing is trusted:

* a branch changes sign there;
* a branch has a local maximum of g below zero that comes close to zero (the variation of g around the
  maximum is as large as its distance from zero): an instability could appear and disappear between
  the points;
* the number of unstable roots at the two ends (counted without any sorting) differs from what the
  branches say, or the sorting of an unstable branch is ambiguous (another root nearly as close to
  its prediction).

Such an interval is split into four and its branches sorted again on the finer points, recursively, until
every crossing lies in an interval where the sorting is unambiguous; there a vectorized Illinois (regula
falsi) iteration follows the branch (the root nearest the straight line between the interval's end
roots) to the zero of g. All cases and intervals are refined together, one batched ``evaluate`` call per
level or iteration.
"""

from __future__ import annotations

import numpy as np

__all__ = ["track_branches", "scan_crossings", "round_off"]

def round_off(eigenvalues):
    """The round-off level of the real parts of each set of eigenvalues (last axis): 1e-10 max(1, max |p|).

    Every route calls an eigenvalue unstable when Re p exceeds it, so that a neutrally stable mode
    (Re p = 0 up to round-off) is never taken for an instability.
    """
    return 1e-10 * np.maximum(1.0, np.abs(eigenvalues).max(axis=-1, keepdims=True))


_PERMUTATION_LIMIT = 4          # up to 4! = 24 candidate orders are compared at once, batched over cases
_AMBIGUOUS = 0.5                # assigned distance over the distance to the next root above this: ambiguous


def track_branches(values, x=None, ambiguity=False):
    """Sort roots into continuous branches along the second-last axis, batched over the leading axes.

    Step i + 1 is matched to step i by the assignment of least total distance to a linear
    prediction from the two steps before (in ``x`` when given), so that branches that come close
    or cross keep their identity. With up to four roots per step every order is compared at once
    for all cases; with more roots each case is solved by ``scipy.optimize.linear_sum_assignment``.

    Parameters
    ----------
    values : ndarray of complex, shape (..., n_steps, m)
    x : ndarray, shape (n_steps,), optional
        Abscissa of the steps (for the prediction on an uneven grid); default the step index.
    ambiguity : bool
        Also return, per step and branch, whether the match was ambiguous: another root (distinct from
        the one given: a multiple root is no alternative) lies less than twice as far from the branch's
        prediction as the root it was given.

    Returns
    -------
    branches : ndarray, shape (..., n_steps, m)
        ``branches[..., i, b] = values[..., i, order[..., i, b]]``.
    order : ndarray of int, shape (..., n_steps, m)
    ambiguous : ndarray of bool, shape (..., n_steps, m)
        Only with ``ambiguity=True``; row 0 is False.
    """
    values = np.asarray(values)
    n_steps, m = values.shape[-2:]
    flat = values.reshape((-1, n_steps, m))
    x = np.arange(n_steps, dtype=float) if x is None else np.asarray(x, dtype=float)
    out = np.empty_like(flat)
    order = np.empty(flat.shape, dtype=int)
    amb = np.zeros(flat.shape, dtype=bool)
    out[:, 0] = flat[:, 0]
    order[:, 0] = np.arange(m)
    if m <= _PERMUTATION_LIMIT:
        from itertools import permutations
        perms = np.array(list(permutations(range(m))), dtype=int)            # (n_perm, m)
    for i in range(1, n_steps):            # a loop over the steps only: each matches on the previous one
        if i == 1:
            pred = out[:, 0]
        else:
            slope = (x[i] - x[i - 1]) / (x[i - 1] - x[i - 2])
            pred = out[:, i - 1] + slope * (out[:, i - 1] - out[:, i - 2])
        if m <= _PERMUTATION_LIMIT:
            cost = np.abs(pred[:, None, :] - flat[:, i][:, perms]).sum(axis=-1)   # (n_case, n_perm)
            cols = perms[np.argmin(cost, axis=-1)]
        else:
            from scipy.optimize import linear_sum_assignment
            cols = np.stack([linear_sum_assignment(np.abs(pred[c][:, None] - flat[c, i][None, :]))[1]
                             for c in range(flat.shape[0])])
        out[:, i] = np.take_along_axis(flat[:, i], cols, axis=-1)
        order[:, i] = cols
        if ambiguity and m > 1:
            here = flat[:, i]
            dist = np.abs(pred[:, :, None] - here[:, None, :])                 # (n_case, branch, root)
            given = np.take_along_axis(dist, cols[:, :, None], axis=-1)[..., 0]
            # a root equal to the one given (a multiple root) is no alternative: the choice makes no difference
            same = np.abs(out[:, i][:, :, None] - here[:, None, :]) <= 1e-9 * np.maximum(
                1.0, np.abs(here).max(axis=-1))[:, None, None]
            dist = np.where(same, np.inf, dist)
            amb[:, i] = given > _AMBIGUOUS * dist.min(axis=-1)
    shape = values.shape
    if ambiguity:
        return out.reshape(shape), order.reshape(shape), amb.reshape(shape)
    return out.reshape(shape), order.reshape(shape)


def _flags(g, valid, amb):
    """Per interval and branch of sorted roots: which intervals need refining, which hold a clean crossing.

    Parameters
    ----------
    g, valid : ndarray (p, n, m)
        Growth rate and validity of the sorted roots at n points of p grids.
    amb : ndarray of bool (p, n, m)
        Ambiguous matches (row j: the step from point j - 1 to j).

    Returns
    -------
    refine : ndarray of bool (p, n - 1)
        The interval needs finer points.
    clean : ndarray of bool (p, n - 1, m)
        The branch changes sign in the interval and its sorting there is unambiguous.
    """
    pos = (g > 0) & valid
    both = valid[:, :-1] & valid[:, 1:]
    change = both & (pos[:, :-1] != pos[:, 1:])
    step_amb = amb[:, 1:]
    # an ambiguous match on a branch that is unstable at either end of the interval
    risky = step_amb & (pos[:, :-1] | pos[:, 1:])
    # a local maximum of g below zero that comes close to zero: an instability may hide between the points
    hump = np.zeros(g.shape[:2], dtype=bool)
    if g.shape[1] >= 3:
        gl, gc, gr = g[:, :-2], g[:, 1:-1], g[:, 2:]
        ok = valid[:, :-2] & valid[:, 1:-1] & valid[:, 2:]
        near = ok & (gc >= gl) & (gc >= gr) & (gc <= 0) & (gc + (gc - np.minimum(gl, gr)) > 0)
        hump[:, 1:-1] = near.any(axis=-1)
    hump_interval = hump[:, :-1] | hump[:, 1:]
    # the number of unstable roots at the two ends against the branches' net change (no sorting involved)
    count = pos.sum(axis=-1)
    net = (pos[:, 1:] & ~pos[:, :-1] & both).sum(axis=-1) - (pos[:, :-1] & ~pos[:, 1:] & both).sum(axis=-1)
    inconsistent = (count[:, 1:] - count[:, :-1]) != net
    refine = risky.any(axis=-1) | hump_interval | inconsistent | (change & step_amb).any(axis=-1)
    clean = change & ~step_amb & ~refine[:, :, None]
    return refine, clean


def scan_crossings(x, roots, evaluate, growth, *, valid=None, speed=None, lowest_speed_at="first",
                   xtol=1e-12, max_depth=12, iterations=100, vectors=None):
    """Every crossing of every branch of every case over a grid, refined (the rule in the module docstring).

    Parameters
    ----------
    x : ndarray (n_steps,)
        Strictly increasing grid of the parameter.
    roots : ndarray of complex (n_case, n_steps, m)
        All m roots of each case at each grid point, in any order.
    evaluate : callable
        ``evaluate(xq, case)`` with float ``xq`` and int ``case`` of shape (p,) returns the m roots of
        those cases at those parameters, shape (p, m) (one batched call).
    growth : callable
        ``growth(values, xq)``: the growth rate of each root, > 0 unstable; ``values`` (..., m) are the
        roots of one case at one parameter (the last axis the whole set), ``xq`` broadcasts with
        ``values[..., 0]``.
    valid : callable, optional
        ``valid(values, xq)``: the roots that count (physical roots of the flutter determinant); default all.
    speed : callable, optional
        ``speed(values, xq)``: the flow speed of each root, which decides onset or restabilization;
        default the parameter itself.
    lowest_speed_at : {"first", "last"}
        The end of the grid at the lowest speed (u_bar grid: first; k grid: last).
    xtol : float
        Relative tolerance on x of the refined crossings.
    max_depth : int
        Levels of four-fold refinement of an interval at most.
    iterations : int
        Illinois iterations at most.
    vectors : callable, optional
        ``vectors(xq, case)`` returns ``(roots, extra)`` with ``extra`` of shape (p, ..., m) (eigenvectors,
        say); used for the final evaluation at the crossings instead of ``evaluate``, so that their
        ``extra`` of the crossing root comes with no further call.

    Returns
    -------
    dict
        ``branches`` (n_case, n_steps, m) the roots sorted into branches, ``growth`` and ``valid`` of
        them; ``unstable_at_start`` (n_case, m) bool per branch at the lowest-speed end;
        ``crossings``: dict of 1-d arrays ``case``, ``branch`` (the branch's index on the grid),
        ``x``, ``value`` (the root there), ``onset`` (bool), ``resolved`` (False where the sorting stayed
        ambiguous at the finest level) and, with ``vectors``, ``extra`` of that root; and ``evaluations``
        (how many root sets were computed).
    """
    x = np.asarray(x, dtype=float)
    roots = np.asarray(roots, dtype=complex)
    n_case, n_steps, m = roots.shape
    valid = (lambda v, xq: np.ones(v.shape, dtype=bool)) if valid is None else valid
    speed = (lambda v, xq: np.broadcast_to(np.asarray(xq, dtype=float)[..., None], v.shape)) \
        if speed is None else speed
    branches, _, amb = track_branches(roots, x, ambiguity=True)
    xg = np.broadcast_to(x[None, :], (n_case, n_steps))
    g = growth(branches, xg)
    ok = valid(branches, xg)
    start = 0 if lowest_speed_at == "first" else -1
    unstable_at_start = (g[:, start] > 0) & ok[:, start]
    evaluations = n_case * n_steps

    # Illinois items: case, branch label, bracket ends and their roots (the whole sorted sets)
    ill = {"case": [], "label": [], "a": [], "b": [], "Va": [], "Vb": [], "resolved": []}
    # refinement items: case, bracket ends, sorted roots at a (labels), roots at b, depth
    ref = {"case": [], "a": [], "b": [], "Va": [], "Vb": []}

    budget = 64 * n_case + 256                   # intervals refined at one level at most (bounded work)

    def collect(case, xa, xb, Va, Vb, refine, clean, depth):
        """Queue the intervals of one level: clean crossings for Illinois, the others for refinement."""
        ci, ii, bi = np.nonzero(clean)
        if ci.size:
            ill["case"].append(case[ci])
            ill["label"].append(bi)
            ill["a"].append(xa[ci, ii])
            ill["b"].append(xb[ci, ii])
            ill["Va"].append(Va[ci, ii])
            ill["Vb"].append(Vb[ci, ii])
            ill["resolved"].append(np.ones(ci.size, dtype=bool))
        ri, rj = np.nonzero(refine)
        if not ri.size:
            return
        width = xb[ri, rj] - xa[ri, rj]
        deep = (depth >= max_depth) | (width <= xtol * np.maximum(1.0, np.abs(xb[ri, rj])))
        if np.count_nonzero(~deep) > budget:      # never an unbounded search: stop refining, say so
            import warnings
            warnings.warn(f"the crossing search needed more than {budget} intervals at refinement level {depth}; "
                          "it stopped refining there (crossings flagged unresolved)", RuntimeWarning, stacklevel=4)
            deep = np.ones_like(deep)
        if np.any(deep):          # finest level: take the sign changes as they are, flagged unresolved
            ri_d, rj_d = ri[deep], rj[deep]
            gd_a = growth(Va[ri_d, rj_d], xa[ri_d, rj_d])
            gd_b = growth(Vb[ri_d, rj_d], xb[ri_d, rj_d])
            vd = valid(Va[ri_d, rj_d], xa[ri_d, rj_d]) & valid(Vb[ri_d, rj_d], xb[ri_d, rj_d])
            di, db = np.nonzero(vd & ((gd_a > 0) != (gd_b > 0)))
            if di.size:
                ill["case"].append(case[ri_d[di]])
                ill["label"].append(db)
                ill["a"].append(xa[ri_d[di], rj_d[di]])
                ill["b"].append(xb[ri_d[di], rj_d[di]])
                ill["Va"].append(Va[ri_d[di], rj_d[di]])
                ill["Vb"].append(Vb[ri_d[di], rj_d[di]])
                ill["resolved"].append(np.zeros(di.size, dtype=bool))
        keep = ~deep
        ref["case"].append(case[ri[keep]])
        ref["a"].append(xa[ri[keep], rj[keep]])
        ref["b"].append(xb[ri[keep], rj[keep]])
        ref["Va"].append(Va[ri[keep], rj[keep]])
        ref["Vb"].append(Vb[ri[keep], rj[keep]])

    refine, clean = _flags(g, ok, amb)
    cases = np.arange(n_case)
    collect(cases, xg[:, :-1], xg[:, 1:], branches[:, :-1], branches[:, 1:], refine, clean, 0)

    # ------------------------------------------------------------------ adaptive refinement
    n_sub = 3
    frac = np.arange(1, n_sub + 1) / (n_sub + 1)
    for depth in range(1, max_depth + 1):
        if not ref["case"]:
            break
        case = np.concatenate(ref["case"])
        a, b = np.concatenate(ref["a"]), np.concatenate(ref["b"])
        Va, Vb = np.concatenate(ref["Va"]), np.concatenate(ref["Vb"])
        for key in ref:
            ref[key] = []
        if case.size == 0:
            break
        xs = a[:, None] + (b - a)[:, None] * frac[None, :]                     # (p, n_sub)
        S = evaluate(xs.ravel(), np.repeat(case, n_sub)).reshape(case.size, n_sub, m)
        evaluations += S.shape[0] * n_sub
        local = np.concatenate([Va[:, None], S, Vb[:, None]], axis=1)           # (p, n_sub + 2, m)
        xl = np.concatenate([a[:, None], xs, b[:, None]], axis=1)
        tl, _, al = track_branches(local, ambiguity=True)                       # uniform local grids
        gl, vl = growth(tl, xl), valid(tl, xl)
        refine, clean = _flags(gl, vl, al)
        collect(case, xl[:, :-1], xl[:, 1:], tl[:, :-1], tl[:, 1:], refine, clean, depth)

    # ------------------------------------------------------------------ Illinois on each clean crossing
    if ill["case"]:
        case = np.concatenate(ill["case"])
        label = np.concatenate(ill["label"])
        a, b = np.concatenate(ill["a"]), np.concatenate(ill["b"])
        Va, Vb = np.concatenate(ill["Va"]), np.concatenate(ill["Vb"])
        resolved = np.concatenate(ill["resolved"])
    else:
        case = label = np.zeros(0, dtype=int)
        a = b = np.zeros(0)
        Va = Vb = np.zeros((0, m), dtype=complex)
        resolved = np.zeros(0, dtype=bool)
    rows = np.arange(case.size)
    la, lb = Va[rows, label], Vb[rows, label]
    fa = growth(Va, a)[rows, label]
    fb = growth(Vb, b)[rows, label]
    sa = speed(Va, a)[rows, label]
    sb = speed(Vb, b)[rows, label]
    onset = np.where(sa > sb, fa > 0, fb > 0)          # unstable on the side of the higher speed

    def root_near(xq, sel, pred, final=False):
        """The root of each selected item's case at xq nearest ``pred``, its growth rate (and extra)."""
        if final and vectors is not None:
            vals, extra = vectors(xq, case[sel])
        else:
            vals, extra = evaluate(xq, case[sel]), None
        j = np.argmin(np.abs(vals - pred[:, None]), axis=-1)
        r = np.arange(sel.size)
        if extra is not None:
            extra = np.take_along_axis(extra, j.reshape((-1,) + (1,) * (extra.ndim - 1)), axis=-1)[..., 0]
        return vals[r, j], growth(vals, xq)[r, j], extra

    side = np.zeros(case.size, dtype=int)
    active = np.flatnonzero(np.abs(b - a) > xtol * np.maximum(1.0, np.abs(b)))
    for _ in range(iterations):
        if active.size == 0:
            break
        aa, bb, ffa, ffb = a[active], b[active], fa[active], fb[active]
        w = bb - aa
        c = np.where(ffb != ffa, bb - ffb * w / np.where(ffb != ffa, ffb - ffa, 1.0), aa + 0.5 * w)
        c = np.clip(c, aa + 1e-3 * w, bb - 1e-3 * w)               # strictly inside: the bracket shrinks
        pred = la[active] + (lb[active] - la[active]) * (c - aa) / w
        lc, fc, _ = root_near(c, active, pred)
        evaluations += active.size
        left = (fc > 0) == (ffa > 0)
        s = side[active]
        a[active] = np.where(left, c, aa)
        la[active] = np.where(left, lc, la[active])
        fa[active] = np.where(left, fc, np.where(s == -1, 0.5 * ffa, ffa))
        b[active] = np.where(left, bb, c)
        lb[active] = np.where(left, lb[active], lc)
        fb[active] = np.where(left, np.where(s == 1, 0.5 * ffb, ffb), fc)
        side[active] = np.where(left, 1, -1)
        done = (np.abs(b[active] - a[active]) <= xtol * np.maximum(1.0, np.abs(b[active]))) | (fc == 0)
        active = active[~done]
    # the crossing: the secant point of the final bracket, its root nearest the branch
    with np.errstate(invalid="ignore", divide="ignore"):
        xc = np.where(fb != fa, b - fb * (b - a) / (fb - fa), 0.5 * (a + b))
    xc = np.clip(np.nan_to_num(xc, nan=0.5), np.minimum(a, b), np.maximum(a, b))
    if case.size:
        with np.errstate(invalid="ignore", divide="ignore"):
            pred = np.where(b > a, la + (lb - la) * (xc - a) / np.where(b > a, b - a, 1.0), la)
        value, _, extra = root_near(xc, rows, pred, final=True)
    else:
        value, extra = np.zeros(0, dtype=complex), None
    order = np.lexsort((xc, case))
    crossings = {"case": case[order], "branch": label[order], "x": xc[order], "value": value[order],
                 "onset": onset[order], "resolved": resolved[order]}
    if vectors is not None:
        crossings["extra"] = None if extra is None else extra[order]
    return {"branches": branches, "growth": g, "valid": ok, "unstable_at_start": unstable_at_start,
            "crossings": crossings, "evaluations": evaluations}

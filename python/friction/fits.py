"""Fits of the sweep results (scipy.optimize.curve_fit), each returning the
parameters with one-standard-deviation uncertainties.

Uncertainties are the square roots of the diagonal of curve_fit's covariance
with the data's standard errors as sigma and absolute_sigma=False, i.e. scaled
by the reduced chi-square: if the scatter is larger than the error bars (the
model is not exact) the uncertainties grow accordingly.

  jop(I, mu, err)        mu(I) = mu1 + (mu2 - mu1) / (1 + I0 / I)     (Jop et al. 2006)
  coordination(I, Z, err) Z = Z1 + Z2 / (b + I)                        (paper Eq. 10)
  solid_fraction(I, phi, err) phi = phi_max - m I                      (paper Eq. 11)
  power_law(I, y, err)   y = A I^alpha (straight line in log-log)
  two_slopes(I, y, err)  log y continuous, slope s1 below I_c and s2 above

A fit that cannot be made (fewer usable points than parameters, no
convergence, bad input to curve_fit) raises FitError saying which fit and
why; points with a non-finite value or error are not usable. Callers report
it (a line of fits.md, a '-' with the reason), they do not swallow it.
"""
import math

import numpy as np
from scipy.optimize import curve_fit

from .errors import FrictionError


class FitError(FrictionError):
    """A fit that failed; str() names the fit and the reason."""


def _fit(name, model, x, y, p0, sigma, **kw):
    """curve_fit, with its failures as FitError naming the fit."""
    try:
        return curve_fit(model, x, y, p0=p0, sigma=sigma, absolute_sigma=False, **kw)
    except (RuntimeError, ValueError, np.linalg.LinAlgError) as e:
        raise FitError(f"{name}: {e}") from None


def _result(names, popt, pcov, x, y, sigma, model):
    perr = np.sqrt(np.diag(pcov))
    res = (y - model(x, *popt)) / sigma
    dof = max(1, len(x) - len(popt))
    return dict(params=dict(zip(names, map(float, popt))), errors=dict(zip(names, map(float, perr))),
                chi2_red=float(np.sum(res ** 2) / dof), n=int(len(x)))


def _arrays(I, y, err):
    I, y = np.asarray(I, float), np.asarray(y, float)
    err = np.ones_like(y) if err is None else np.asarray(err, float)
    ok = np.isfinite(I) & np.isfinite(y) & np.isfinite(err) & (err > 0) & (I > 0)
    return I[ok], y[ok], err[ok]


def _enough(name, x, n):
    """FitError unless x has at least n points (one per parameter)."""
    if len(x) < n:
        raise FitError(f"{name}: {len(x)} usable points for {n} parameters (points with a finite value, a "
                       "positive finite error and I > 0)")


def jop_model(I, mu1, mu2, I0):
    return mu1 + (mu2 - mu1) / (1.0 + I0 / I)


def jop(I, mu, err=None):
    I, mu, err = _arrays(I, mu, err)
    _enough("Jop fit", I, 3)
    p0 = (float(np.min(mu)), float(np.max(mu)) * 1.1, float(np.median(I)))
    popt, pcov = _fit("Jop fit", jop_model, I, mu, p0, err, maxfev=20000,
                      bounds=([-np.inf, -np.inf, 1e-8], [np.inf, np.inf, np.inf]))
    return _result(("mu1", "mu2", "I0"), popt, pcov, I, mu, err, jop_model)


def coordination_model(I, Z1, Z2, b):
    return Z1 + Z2 / (b + I)


def coordination(I, Z, err=None):
    I, Z, err = _arrays(I, Z, err)
    _enough("Eq. 10 fit", I, 3)
    p0 = (float(np.min(Z)) - 0.5, 0.1, 0.05)
    popt, pcov = _fit("Eq. 10 fit", coordination_model, I, Z, p0, err, maxfev=20000,
                      bounds=([-np.inf, 0.0, 1e-6], [np.inf, np.inf, np.inf]))
    return _result(("Z1", "Z2", "b"), popt, pcov, I, Z, err, coordination_model)


def phi_model(I, phi_max, m):
    return phi_max - m * I


def solid_fraction(I, phi, err=None):
    I, phi, err = _arrays(I, phi, err)
    _enough("Eq. 11 fit", I, 2)
    popt, pcov = _fit("Eq. 11 fit", phi_model, I, phi, (float(np.max(phi)), 0.1), err)
    return _result(("phi_max", "m"), popt, pcov, I, phi, err, phi_model)


def _line(x, c, s):
    return c + s * x


def power_law(I, y, err=None):
    """y = A I^alpha, fitted as log y = log A + alpha log I with sigma_log = err / y."""
    I, y, err = _arrays(I, y, err)
    keep = y > 0
    I, y, err = I[keep], y[keep], err[keep]
    _enough("power law", I, 2)
    lx, ly, ls = np.log(I), np.log(y), err / y
    popt, pcov = _fit("power law", _line, lx, ly, (0.0, 1.0), ls)
    out = _result(("logA", "alpha"), popt, pcov, lx, ly, ls, _line)
    out["params"]["A"] = math.exp(out["params"]["logA"])
    out["errors"]["A"] = out["params"]["A"] * out["errors"]["logA"]
    return out


def two_slopes_model(lx, c, s1, s2, lxc):
    return np.where(lx < lxc, c + s1 * (lx - lxc), c + s2 * (lx - lxc))


def two_slopes(I, y, err=None):
    """log y = c + s1 (log I - log I_c) below I_c, c + s2 (log I - log I_c) above
    (continuous at the crossing I_c). Returns s1, s2, I_c with uncertainties
    (I_c's from log I_c's by the delta method)."""
    I, y, err = _arrays(I, y, err)
    keep = y > 0
    I, y, err = I[keep], y[keep], err[keep]
    _enough("two-slopes fit", I, 4)
    lx, ly, ls = np.log(I), np.log(y), err / y
    best = None
    # curve_fit is local and the model has a kink: start from several crossings
    for lxc0 in np.linspace(lx.min(), lx.max(), 9)[1:-1]:
        try:
            popt, pcov = curve_fit(two_slopes_model, lx, ly, p0=(float(np.interp(lxc0, lx, ly)), -1.0, -2.0, lxc0),
                                   sigma=ls, absolute_sigma=False, maxfev=20000)
        except RuntimeError:
            continue
        chi2 = float(np.sum(((ly - two_slopes_model(lx, *popt)) / ls) ** 2))
        if np.all(np.isfinite(pcov)) and (best is None or chi2 < best[0]):
            best = (chi2, popt, pcov)
    if best is None:
        raise FitError(f"two-slopes fit: no fit converged from any of 7 starting crossings")
    out = _result(("c", "s1", "s2", "logIc"), best[1], best[2], lx, ly, ls, two_slopes_model)
    out["params"]["Ic"] = math.exp(out["params"]["logIc"])
    out["errors"]["Ic"] = out["params"]["Ic"] * out["errors"]["logIc"]
    return out


def describe(name, fit):
    p, e = fit["params"], fit["errors"]
    parts = [f"{k} = {p[k]:.4g} +- {e[k]:.2g}" for k in p if k in e and not k.startswith("log")]
    return f"{name}: " + ", ".join(parts) + f" (chi2/dof {fit['chi2_red']:.2f}, {fit['n']} points)"

"""friction.fits recovers known parameters from synthetic data with noise.

Each case draws data from the model with known parameters and Gaussian noise
of known size (seeded), fits it, and requires every parameter to lie within
4 reported standard deviations of the truth (a 6e-5 chance per parameter for
a correct fit, so a failure means the fit or its uncertainty is wrong), and
the reported uncertainty to be within a factor 3 of the spread of the
estimates over 40 independent draws (so the error bars mean what they say).
"""
import sys

import numpy as np
from friction import fits

I = np.logspace(-3, 0, 26)
failed = 0


def check(ok, what):
    global failed
    print(("PASS " if ok else "FAIL ") + what, flush=True)
    failed += 0 if ok else 1


def case(name, fit, model, truth, rel_noise, keys):
    rng = np.random.default_rng(15485863)
    y0 = model(I, *truth)
    estimates, first = [], None
    for draw in range(40):
        err = rel_noise * np.abs(y0)
        y = y0 + err * rng.standard_normal(len(I))
        f = fit(I, y, err)
        estimates.append([f["params"][k] for k in keys])
        first = first or f
    estimates = np.array(estimates)
    for n, k in enumerate(keys):
        t, p, e = truth[n], first["params"][k], first["errors"][k]
        check(abs(p - t) <= 4 * e, f"{name}: {k} = {p:.5g} +- {e:.2g}, truth {t:.5g}")
        spread = np.std(estimates[:, n], ddof=1)
        check(spread / 3 <= e <= 3 * spread, f"{name}: {k} error {e:.2g} vs spread over draws {spread:.2g}")


case("jop", fits.jop, fits.jop_model, (0.36, 0.65, 0.28), 0.01, ["mu1", "mu2", "I0"])
case("Eq. 10", fits.coordination, fits.coordination_model, (0.5, 0.25, 0.07), 0.01, ["Z1", "Z2", "b"])
case("Eq. 11", fits.solid_fraction, fits.phi_model, (0.59, 0.16), 0.002, ["phi_max", "m"])
case("power law", fits.power_law, lambda x, A, a: A * x ** a, (3.0, 2.4), 0.05, ["A", "alpha"])


# two slopes: Z phi / I ~ I^-1 below I_c = 0.1 and ~ I^-2 above (continuous)
def broken(x, c, s1, s2, Ic):
    return np.exp(fits.two_slopes_model(np.log(x), c, s1, s2, np.log(Ic)))


case("two slopes", fits.two_slopes, broken, (np.log(20.0), -1.0, -2.0, 0.1), 0.02, ["c", "s1", "s2", "Ic"])
print(f"test_fits: {'FAILED' if failed else 'passed'} ({failed} failures)")
sys.exit(1 if failed else 0)

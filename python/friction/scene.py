"""The shear cell's fixed parameters (inputs/shear_params.lmp's defaults)."""

SCENE = dict(d=1e-3, rho=2500.0, P=1000.0)

# the grains' volume-equivalent diameter: d uniform in 0.8 .. 1.2 d (mean of d^3)
D_VOL = SCENE["d"] * ((0.8 ** 3 + 1.2 ** 3) / 2) ** (1 / 3)

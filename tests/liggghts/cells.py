"""The cells of inputs/in.shear that several tests pack with the same
parameters, and so share through the CTest fixture `packings`
(pack_cells.py packs each once; harness.use_packing reads it). A test adds
the stage-(5) parameters (I, strain) to its cell; these do not change the
packing (harness.NOT_PACKING)."""

# test_wall_servo (steady at I = 0.01 and 0.3, the pressure step): 600 grains,
# layer ~6 d~, the paper's stiffness 1e4
SERVO = dict(N=600, hd=6, nthermo=100000, np_pack=20000, tcomp=30, stiff=1e4)
# test_dissipation_shear, test_wall_state (LIGGGHTS) and
# test_lammps_shear, test_cross_engine (LAMMPS): 600 grains, stiffness 1e3
SHEAR = dict(N=600, hd=6, nthermo=100000, np_pack=20000, tcomp=20, stiff=1e3)
# test_hard's cells (300 grains, stiffness 1e3) and test_misuse's sheared packing
HARD = dict(N=300, hd=6, stiff=1e3, nthermo=100000, np_pack=15000, np_dense=15000, tcomp=15, trelax=3)
# test_hard quasistatic and stiffness (soft grains)
HARD_SOFT = dict(HARD, stiff=1e2)

# (engine, cell) of every shared packing
PACKED = [("liggghts", SERVO), ("liggghts", SHEAR), ("liggghts", HARD), ("liggghts", HARD_SOFT),
          ("lammps", SHEAR)]

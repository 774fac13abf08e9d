find_package(GTest REQUIRED)
add_executable(core_tests
  core/test_arg_parse.cpp
  core/test_pressure_servo.cpp
  core/test_dissipation_args.cpp
  core/test_contact_power.cpp
  core/test_contact_rates_split.cpp
  core/test_contact_rolling.cpp
  core/test_contact_cohesion.cpp
  core/test_contact_hysteresis.cpp
  core/test_hertz_history_contact.cpp
  core/test_contact_laws.cpp
  core/test_lammps_gran_classic.cpp
  core/test_lammps_granular.cpp
  core/test_wall_contact.cpp
  core/test_friction_law.cpp
  core/test_running_stats.cpp
  core/test_restitution.cpp
  core/test_timestep_guard.cpp
  core/test_layer_geometry.cpp
  core/test_kinetic_stress.cpp
  core/test_dissipation_sample.cpp
  core/test_output_layout.cpp
  core/test_sample_sums.cpp
  core/test_pressure_wall_outputs.cpp)
target_link_libraries(core_tests PRIVATE friction_core GTest::gtest_main)
target_compile_definitions(core_tests PRIVATE FRICTION_LAYOUT1_KEYS="${CMAKE_CURRENT_SOURCE_DIR}/core/layout1_keys.txt")
include(GoogleTest)
gtest_discover_tests(core_tests PROPERTIES LABELS core)

# Integration tests: LIGGGHTS runs of liggghts-friction, checked by Python
# scripts (Debian's /usr/bin/python3, which sees apt's numpy).
set(FRICTION_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with Debian's modules")
# The Python package (python/friction) and the paper's study (studies/hurley2015) on the tests' path;
# FRICTION_TEST=1: the package lets Open MPI run as root and oversubscribe (tests and CI only).
set(FRICTION_PY_ENV "PYTHONPATH=${CMAKE_SOURCE_DIR}/python:${CMAKE_SOURCE_DIR}/studies/hurley2015;FRICTION_TEST=1;PYTHONDONTWRITEBYTECODE=1")
# Options of the LIGGGHTS and LAMMPS tests: PROCESSORS N, the most MPI ranks
# (or parallel runs) the test starts at once, so that `ctest -j` does not
# oversubscribe the cores; PACKINGS, the test reads shared packings (fixture
# `packings` below); RESOURCE_LOCK, files it shares with other tests.
set(FRICTION_PACKINGS ${CMAKE_CURRENT_BINARY_DIR}/packings)
function(friction_test_properties name packings processors resource_lock)
  if(processors)
    set_tests_properties(${name} PROPERTIES PROCESSORS ${processors})
  endif()
  if(packings)
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT "FRICTION_PACKINGS=${FRICTION_PACKINGS}")
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED packings)
  endif()
  if(resource_lock)
    set_tests_properties(${name} PROPERTIES RESOURCE_LOCK "${resource_lock}")
  endif()
endfunction()
function(friction_liggghts_test name)
  if(NOT TARGET liggghts-friction)  # LIGGGHTS not found: its tests are not registered
    return()
  endif()
  cmake_parse_arguments(T "PACKINGS" "TIMEOUT;SCRIPT;PROCESSORS" "ARGS;LABELS;RESOURCE_LOCK" ${ARGN})
  if(NOT T_SCRIPT)
    set(T_SCRIPT ${name})
  endif()
  add_test(NAME ${name} COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/liggghts/${T_SCRIPT}.py ${T_ARGS})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "FRICTION_EXE=$<TARGET_FILE:liggghts-friction>;FRICTION_RESTITUTION=$<TARGET_FILE:friction-restitution>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;${FRICTION_PY_ENV}"
    TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
  friction_test_properties(${name} "${T_PACKINGS}" "${T_PROCESSORS}" "${T_RESOURCE_LOCK}")
endfunction()
# Fixture `packings`: the cells several tests pack with the same parameters
# (tests/liggghts/cells.py), packed once on one rank into build/tests/packings
# (kept while the executables and inputs/ are unchanged). A test run alone
# (ctest -R) brings the fixture with it; the scripts run by hand pack as before.
if(TARGET liggghts-friction)
  add_test(NAME packings COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/liggghts/pack_cells.py)
  set(env "FRICTION_EXE=$<TARGET_FILE:liggghts-friction>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;FRICTION_PACKINGS=${FRICTION_PACKINGS};${FRICTION_PY_ENV}")
  if(TARGET lammps-friction)
    list(APPEND env "FRICTION_LAMMPS_EXE=$<TARGET_FILE:lammps-friction>")
  else()
    list(APPEND env "FRICTION_LAMMPS_EXE=${CMAKE_BINARY_DIR}/no-lammps-friction")
  endif()
  set_tests_properties(packings PROPERTIES ENVIRONMENT "${env}" TIMEOUT 1800 LABELS "fixture" PROCESSORS 2
                       FIXTURES_SETUP packings RESOURCE_LOCK packings)
endif()
friction_liggghts_test(test_wall_bad_input TIMEOUT 600 LABELS "wall;input" PROCESSORS 2)
friction_liggghts_test(test_wall_servo_steady_I0.3 SCRIPT test_wall_servo ARGS steady 0.3 TIMEOUT 1500 LABELS "wall;servo"
                       PROCESSORS 2 PACKINGS)
friction_liggghts_test(test_wall_servo_steady_I0.01 SCRIPT test_wall_servo ARGS steady 0.01 TIMEOUT 1500 LABELS "wall;servo;slow"
                       PROCESSORS 2 PACKINGS)
friction_liggghts_test(test_wall_servo_step SCRIPT test_wall_servo ARGS step TIMEOUT 1500 LABELS "wall;servo;slow" PROCESSORS 2 PACKINGS)
friction_liggghts_test(test_wall_state TIMEOUT 1500 LABELS "wall;mpi;restart" PROCESSORS 2 PACKINGS)
friction_liggghts_test(test_dissipation_collision TIMEOUT 900 LABELS "dissipation")
friction_liggghts_test(test_dissipation_bad_input TIMEOUT 600 LABELS "dissipation;input" PROCESSORS 2)
# The energy closure at dt, dt/2, dt/4 (phase-averaged collisions): second order; a window cut through
# contacts: first order, its half sample (label convergence)
friction_liggghts_test(test_dissipation_dt TIMEOUT 300 LABELS "dissipation;convergence" PROCESSORS 2)
# the every-step energy ledger (keyword ledger; tests/liggghts/test_ledger.py)
foreach(part forces rates closure misuse)
  friction_liggghts_test(test_ledger_${part} SCRIPT test_ledger ARGS ${part} TIMEOUT 600 LABELS "dissipation;ledger")
endforeach()
friction_liggghts_test(test_ledger_ranks SCRIPT test_ledger ARGS ranks TIMEOUT 600 LABELS "dissipation;ledger;mpi" PROCESSORS 2)
friction_liggghts_test(test_ledger_restart SCRIPT test_ledger ARGS restart TIMEOUT 600 LABELS "dissipation;ledger;restart")
# Each supported contact law against LIGGGHTS' forces and energy (label laws).
foreach(law hertz hooke hooke/stiffness hertz/stiffness)
  string(REPLACE "/" "_" tag ${law})
  friction_liggghts_test(test_contact_law_${tag} SCRIPT test_contact_laws ARGS ${law} TIMEOUT 900 LABELS "dissipation;laws")
  friction_liggghts_test(test_contact_law_${tag}_no_history SCRIPT test_contact_laws ARGS ${law} no_history
                         TIMEOUT 900 LABELS "dissipation;laws")
endforeach()
friction_liggghts_test(test_tutorial_hertz TIMEOUT 1500 LABELS "dissipation;laws;mpi" PROCESSORS 2)
# One grain on a fix wall/gran wall: forces against LIGGGHTS', energy, a moving wall (label walls).
foreach(law hertz hertz/stiffness hooke hooke/stiffness)
  string(REPLACE "/" "_" tag ${law})
  foreach(wall primitive mesh)
    friction_liggghts_test(test_wall_contacts_${wall}_${tag} SCRIPT test_wall_contacts ARGS ${law} ${wall}
                           TIMEOUT 900 LABELS "dissipation;laws;walls")
  endforeach()
endforeach()
# A wall's own contact settings, different from the pair style's, read from its model (issue 23).
# (the second is inputs/in.shear's law: pair and compute tangential_damping off, a wall at its default)
foreach(case "hertz;primitive;-;tangential_damping off"
             "hertz/stiffness;mesh;tangential_damping off;-;tangential_damping off"
             "hooke;primitive;-;limitForce on")
  list(GET case 0 law)
  list(GET case 1 wall)
  list(GET case 2 popts)
  list(GET case 3 wopts)
  string(REPLACE "/" "_" tag "${law}_${wall}_pair_${popts}_wall_${wopts}")
  string(REPLACE " " "_" tag "${tag}")
  friction_liggghts_test(test_wall_settings_${tag} SCRIPT test_wall_contacts ARGS ${case}
                         TIMEOUT 900 LABELS "dissipation;laws;walls")
  friction_liggghts_test(test_wall_settings_${tag}_np2 SCRIPT test_wall_contacts ARGS --np 2 ${case}
                         TIMEOUT 900 LABELS "dissipation;laws;walls;mpi" PROCESSORS 2)
endforeach()
# Tutorial-style scenes with fix wall/gran walls: the energy balance on 1 and 2 ranks.
# A sphere rolling on a floor with rolling resistance: its deceleration against the closed form, the energy it loses
# against the rolling dissipation (issue 26).
foreach(rolling cdt epsd2 epsd epsd3)
  foreach(wall primitive mesh)
    friction_liggghts_test(test_rolling_sphere_${rolling}_${wall} SCRIPT test_rolling_sphere ARGS ${rolling} ${wall}
                           TIMEOUT 600 LABELS "dissipation;walls;rolling;mpi" PROCESSORS 2)
  endforeach()
endforeach()
# Cohesive collisions (issue 26): the cohesion's energy given back by an undamped contact, the balance of a
# damped one that sticks, on a pair and on primitive and mesh walls.
foreach(cohesion sjkr sjkr2)
  foreach(target pair primitive mesh)
    friction_liggghts_test(test_cohesion_${cohesion}_${target} SCRIPT test_cohesion ARGS ${cohesion} ${target}
                           TIMEOUT 600 LABELS "dissipation;laws;cohesion;mpi" PROCESSORS 2)
  endforeach()
endforeach()
# Head-on collisions under hooke/hysteresis (issue 26): e against the Walton-Braun closed form, the loss in Gamma_p.
foreach(target pair primitive mesh)
  friction_liggghts_test(test_hysteresis_${target} SCRIPT test_hysteresis ARGS ${target}
                         TIMEOUT 600 LABELS "dissipation;laws;hysteresis;mpi" PROCESSORS 2)
endforeach()
# The same with rolling resistance on the pair style and every wall (issue 26): forces and torques checked.
foreach(scene packing drum)
  friction_liggghts_test(test_tutorial_walls_${scene} SCRIPT test_tutorial_walls ARGS ${scene} TIMEOUT 1500
                         LABELS "dissipation;laws;walls;mpi" PROCESSORS 2)
  foreach(rolling cdt epsd2 epsd epsd3)
    friction_liggghts_test(test_tutorial_walls_${scene}_${rolling} SCRIPT test_tutorial_walls ARGS ${scene} ${rolling}
                           TIMEOUT 1500 LABELS "dissipation;laws;walls;mpi;rolling" PROCESSORS 2)
  endforeach()
  # with cohesion too (the public scripts' sjkr + cdt; sjkr2 + epsd2), on the pair style and every wall
  # and hooke/hysteresis, alone and with cohesion and rolling resistance
  foreach(mix sjkr+cdt sjkr2+epsd2 hysteresis hysteresis+sjkr+epsd2)
    string(REPLACE "+" "_" tag ${mix})
    friction_liggghts_test(test_tutorial_walls_${scene}_${tag} SCRIPT test_tutorial_walls ARGS ${scene} ${mix}
                           TIMEOUT 1500 LABELS "dissipation;laws;walls;mpi;rolling;cohesion" PROCESSORS 2)
  endforeach()
endforeach()
friction_liggghts_test(test_misuse TIMEOUT 900 LABELS "dissipation;wall;input" PROCESSORS 2 PACKINGS)
# compute dissipation/atom and dissipation/local: sums against the global columns on 1 and 2 ranks,
# a fix wall/gran contact, misuse (tests/lammps/test_lammps_dissipation_atom.py: the same on LAMMPS)
friction_liggghts_test(test_dissipation_atom_sums SCRIPT test_dissipation_atom ARGS sums TIMEOUT 300
                       LABELS "dissipation;peratom;mpi" PROCESSORS 2)
friction_liggghts_test(test_dissipation_atom_wall SCRIPT test_dissipation_atom ARGS wall TIMEOUT 300
                       LABELS "dissipation;peratom;walls")
friction_liggghts_test(test_dissipation_atom_misuse SCRIPT test_dissipation_atom ARGS misuse TIMEOUT 300
                       LABELS "dissipation;peratom;input")
# tools/friction fields shear on the committed state's point 21, 400 steps on 1 and 2 ranks: the dumped
# per-grain and per-contact diss sum to the global diss of each sample (1e-9), the pictures are written
friction_liggghts_test(test_fields_shear TIMEOUT 300 LABELS "dissipation;peratom;tools;mpi" PROCESSORS 2)
friction_liggghts_test(test_restart_records TIMEOUT 600 LABELS "dissipation;restart;mpi" PROCESSORS 2)
friction_liggghts_test(test_named_outputs TIMEOUT 600 LABELS "dissipation;wall;input;mpi" PROCESSORS 2)
friction_liggghts_test(test_quickstart TIMEOUT 600 LABELS "dissipation;docs")
set_tests_properties(test_quickstart PROPERTIES SKIP_RETURN_CODE 77)
friction_liggghts_test(test_wall_extremes TIMEOUT 600 LABELS "wall;input;mpi" PROCESSORS 2)
friction_liggghts_test(test_force_check TIMEOUT 900 LABELS "dissipation;walls;mpi" PROCESSORS 2)
friction_liggghts_test(test_deform_ghosts TIMEOUT 900 LABELS "dissipation;mpi" PROCESSORS 2)
friction_liggghts_test(test_shear_checks TIMEOUT 900 LABELS "input;scene" PROCESSORS 2)
friction_liggghts_test(test_restitution TIMEOUT 300 LABELS "restitution")
friction_liggghts_test(test_restitution_bad_input SCRIPT test_restitution ARGS bad_input TIMEOUT 300 LABELS "restitution;input")
friction_liggghts_test(test_sweep TIMEOUT 900 LABELS "sweep" PROCESSORS 2)
friction_liggghts_test(test_sweep_warm TIMEOUT 900 LABELS "sweep")
friction_liggghts_test(test_sweep_quick TIMEOUT 600 LABELS "sweep")
friction_liggghts_test(test_sweep_segregation TIMEOUT 300 LABELS "sweep")
friction_liggghts_test(test_valgrind TIMEOUT 1800 LABELS "valgrind")
# Hard cases (label hard): each either completes sane or stops with a named ERROR.
# (one rank each; the cases on the shared cells cells.HARD and HARD_SOFT read the fixture's packings)
foreach(case quasistatic rapid friction elastic limitforce timestep stiffness geometry steps long)
  set(packings "")
  if(case MATCHES "^(quasistatic|rapid|timestep|stiffness|steps)$")
    set(packings PACKINGS)
  endif()
  set(labels "hard")
  if(case STREQUAL "long")
    set(labels "hard;slow")  # 1e6 steps
  endif()
  friction_liggghts_test(test_hard_${case} SCRIPT test_hard ARGS ${case} TIMEOUT 1800 LABELS "${labels}" ${packings})
endforeach()
# The Python tools' tests (tests/tools/, label tools): the package and the study on the path
# (FRICTION_PY_ENV); the figures need friction-restitution.
function(friction_tools_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LABELS" ${ARGN})
  add_test(NAME ${name} COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/${name}.py)
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "FRICTION_RESTITUTION=$<TARGET_FILE:friction-restitution>;MPLBACKEND=Agg;${FRICTION_PY_ENV}"
    TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
endfunction()
friction_tools_test(test_fits TIMEOUT 300 LABELS "tools")
friction_tools_test(test_decumulate TIMEOUT 300 LABELS "tools;sweep")
friction_tools_test(test_sweep_files TIMEOUT 300 LABELS "tools;sweep")
friction_tools_test(test_sweep_cost TIMEOUT 300 LABELS "tools;sweep")
friction_tools_test(test_sweep_targets TIMEOUT 300 LABELS "tools;sweep")
friction_tools_test(test_sweep_input TIMEOUT 600 LABELS "tools;sweep;input")
friction_tools_test(test_figures TIMEOUT 300 LABELS "tools")
friction_tools_test(test_rolling TIMEOUT 300 LABELS "tools")
# (packs its own cell on 2 ranks, not the shared one: its check that the lab frame is far off, sum m v_x^2 / V
# >= 10 x the fluctuation stress, has a margin of the realization's: 11.2 on its own packing, 9.1 on the shared one)
friction_liggghts_test(test_kinetic_profile TIMEOUT 1500 LABELS "dissipation;mpi;profile" PROCESSORS 4)
friction_liggghts_test(test_momentum_balance TIMEOUT 1800 LABELS "dissipation;mpi;statistical;slow" PROCESSORS 2)
friction_liggghts_test(test_dissipation_shear_I0.1 SCRIPT test_dissipation_shear ARGS 0.1 TIMEOUT 1500 LABELS "dissipation;mpi"
                       PROCESSORS 4 PACKINGS)
friction_liggghts_test(test_dissipation_shear_I0.3 SCRIPT test_dissipation_shear ARGS 0.3 TIMEOUT 1500 LABELS "dissipation;mpi;slow"
                       PROCESSORS 4 PACKINGS)  # the same checks as I0.1, a 10-strain window
# Keeps the benchmark programs working on a tiny case (no timing is asserted).
function(friction_benchmark_smoke name)
  if(NOT TARGET liggghts-friction)
    return()
  endif()
  add_test(NAME benchmark_${name}_smoke COMMAND ${FRICTION_PYTHON} ${CMAKE_SOURCE_DIR}/benchmarks/${name}.py ${ARGN})
  set_tests_properties(benchmark_${name}_smoke PROPERTIES
    ENVIRONMENT "FRICTION_EXE=$<TARGET_FILE:liggghts-friction>;FRICTION_RESTITUTION=$<TARGET_FILE:friction-restitution>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;${FRICTION_PY_ENV}"
    TIMEOUT 600 LABELS "bench;slow")  # keep the benchmark programs working: not needed for a quick check
endfunction()
friction_benchmark_smoke(overhead --grains 400 --hd 6 --steps 200 --rounds 1)
friction_benchmark_smoke(scaling --grains 400 --hd 6 --steps 200 --rounds 1)
friction_benchmark_smoke(speed_error smoke)
if(TEST benchmark_scaling_smoke)
  set_tests_properties(benchmark_scaling_smoke PROPERTIES PROCESSORS 2)  # --ranks 1,2
  set_tests_properties(benchmark_speed_error_smoke PROPERTIES PROCESSORS 2)  # --jobs 2: two runs side by side
endif()
# LIGGGHTS' own tutorials (Debian's liggghts package) with compute dissipation added: the grains' energy
# balance closes within 1 % (packing: primitive walls; movingMeshGran: moving mesh and primitive walls, hooke;
# conveyor: a moving mesh belt; cohesion: cohesion sjkr; hysteresis: model hooke/hysteresis).
if(TARGET liggghts-friction AND EXISTS /usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public)
  add_test(NAME test_tutorials COMMAND ${FRICTION_PYTHON} -m friction tutorials
           --only packing,movingMeshGran,conveyor,cohesion,hysteresis --cap 5000 --window 500 --check 0.01
           --work ${CMAKE_CURRENT_BINARY_DIR}/tutorials)
  set_tests_properties(test_tutorials PROPERTIES
    ENVIRONMENT "FRICTION_EXE=$<TARGET_FILE:liggghts-friction>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;${FRICTION_PY_ENV}"
    TIMEOUT 900 LABELS "dissipation;laws;walls;tools")
endif()
# LAMMPS' own granular examples (Debian's lammps-examples) with compute dissipation added: the grains' energy
# balance closes within 1 % where the laws are counted (pour: gran/hooke/history and zplane walls; pour.2d:
# gran/hertz/history, xplane/yplane walls, 2d; granregion.funnel: a wall/gran/region union; granregion.box,
# hybrid gran/hooke and a rotating wall/gran/region block, and pour.flatwall, pair_style granular with jkr,
# each at half its time step: at their own the residuals are -1.2e-2 and -1.2e-2, at dt/2 -3.9e-3 and -7.6e-4);
# the others stop with an ERROR naming the rigid body fix or the triclinic box, or (granregion.mixer) carry
# the WARNING of a region moving through its sub-regions; pour.drum, whose grains left above the drum fall in
# through its region walls, carries the WARNING of those entries and closes within 0.1 with their energy
# (wg_entry_power; the residual first order in dt, +8.1e-2 at its own, +88 % without the channel).
if(TARGET lammps-friction AND EXISTS /usr/share/doc/lammps-examples/examples/granregion)
  set(_lex_env "FRICTION_LAMMPS_EXE=$<TARGET_FILE:lammps-friction>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;${FRICTION_PY_ENV}")
  add_test(NAME test_lammps_examples COMMAND ${FRICTION_PYTHON} -m friction lammps-examples
           --only pour,pour.2d,granregion.funnel,granregion.mixer,pour.drum,rigid.gravity,pour.2d.molecule,multi.granular
           --cap 8000 --window 500 --check 0.01 --work ${CMAKE_CURRENT_BINARY_DIR}/lammps-examples)
  add_test(NAME test_lammps_examples_half_dt COMMAND ${FRICTION_PYTHON} -m friction lammps-examples
           --only granregion.box,pour.flatwall --dt-scale 0.5 --cap 5000 --window 1000 --check 0.01
           --work ${CMAKE_CURRENT_BINARY_DIR}/lammps-examples-half-dt)
  # on 2 ranks (the pour, a region union, the drum's rotating regions, fix balance)
  add_test(NAME test_lammps_examples_np2 COMMAND ${FRICTION_PYTHON} -m friction lammps-examples
           --only pour,granregion.funnel,pour.drum --np 2 --cap 8000 --window 500 --check 0.01
           --work ${CMAKE_CURRENT_BINARY_DIR}/lammps-examples-np2)
  set_tests_properties(test_lammps_examples test_lammps_examples_half_dt PROPERTIES ENVIRONMENT "${_lex_env}"
                       TIMEOUT 900 LABELS "lammps;dissipation;walls;tools")
  set_tests_properties(test_lammps_examples_np2 PROPERTIES ENVIRONMENT "${_lex_env}"
                       TIMEOUT 900 LABELS "lammps;dissipation;walls;tools;mpi" PROCESSORS 2)
endif()
friction_tools_test(test_engine_output TIMEOUT 60 LABELS "tools")
friction_tools_test(test_columns TIMEOUT 120 LABELS "tools;docs")
friction_tools_test(test_paper_table TIMEOUT 120 LABELS "tools")
foreach(t test_friction_measures test_balance_drift test_compare_presets test_breathing test_fit_failures test_package
        test_rejudge test_error_check test_long_windows)
  friction_tools_test(${t} TIMEOUT 120 LABELS "tools")
endforeach()
friction_tools_test(test_doc_blocks TIMEOUT 120 LABELS "tools;docs")
friction_tools_test(test_sweep_state TIMEOUT 120 LABELS "tools;sweep")
friction_tools_test(test_sweep_editing TIMEOUT 300 LABELS "tools;sweep")
friction_tools_test(test_sweep_segregated_start TIMEOUT 300 LABELS "tools;sweep")
friction_tools_test(test_table_readers TIMEOUT 600 LABELS "tools;input")
friction_tools_test(test_fields TIMEOUT 120 LABELS "tools;peratom")  # friction.fields on synthetic dumps, misuse

# LAMMPS runs of lammps-friction (tests/lammps/, label lammps), checked by
# Python scripts like the LIGGGHTS ones; without LAMMPS one skipped test says so.
function(friction_lammps_test name)
  cmake_parse_arguments(T "PACKINGS" "TIMEOUT;SCRIPT;PROCESSORS" "ARGS;LABELS;RESOURCE_LOCK" ${ARGN})
  if(NOT T_SCRIPT)
    set(T_SCRIPT ${name})
  endif()
  add_test(NAME ${name} COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lammps/${T_SCRIPT}.py ${T_ARGS})
  set(env "FRICTION_LAMMPS_EXE=$<TARGET_FILE:lammps-friction>;FRICTION_LAMMPS_CHECK=$<TARGET_FILE:lammps-friction-check>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;${FRICTION_PY_ENV}")
  if(TARGET liggghts-friction)
    list(APPEND env "FRICTION_EXE=$<TARGET_FILE:liggghts-friction>")
  else()
    list(APPEND env "FRICTION_EXE=")  # test_cross_engine skips
    set(T_PACKINGS FALSE)  # the fixture is LIGGGHTS' test
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}" TIMEOUT ${T_TIMEOUT} LABELS "lammps;${T_LABELS}"
                       SKIP_RETURN_CODE 77)
  friction_test_properties(${name} "${T_PACKINGS}" "${T_PROCESSORS}" "${T_RESOURCE_LOCK}")
endfunction()
if(TARGET lammps-friction)
  # lammps-friction plus a test-only fix that compares the compute's contact
  # forces with LAMMPS' atom->f and atom->torque (test_lammps_forces)
  add_executable(lammps-friction-check lammps/force_check.cpp)
  target_link_libraries(lammps-friction-check PRIVATE friction_lammps_styles)
  set_target_properties(lammps-friction-check PROPERTIES BUILD_RPATH "$<TARGET_FILE_DIR:friction_lammps_styles>"
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  friction_lammps_test(test_lammps_forces TIMEOUT 300 LABELS "dissipation;mpi" PROCESSORS 2)
  friction_lammps_test(test_lammps_collision TIMEOUT 300 LABELS "dissipation")
  friction_lammps_test(test_lammps_shear TIMEOUT 900 LABELS "dissipation;wall;servo;mpi;restart" PROCESSORS 4 PACKINGS)
  friction_lammps_test(test_lammps_bad_input TIMEOUT 600 LABELS "dissipation;wall;input" PROCESSORS 2)
  friction_lammps_test(test_lammps_force_check TIMEOUT 900 LABELS "dissipation;mpi" PROCESSORS 2)
  friction_lammps_test(test_lammps_region_corner TIMEOUT 300 LABELS "dissipation;wall")
  friction_lammps_test(test_lammps_region_entry TIMEOUT 300 LABELS "dissipation;wall")
  friction_lammps_test(test_lammps_jkr_wall TIMEOUT 300 LABELS "dissipation;wall")
  friction_lammps_test(test_lammps_sweep TIMEOUT 900 LABELS "sweep;tools")
  friction_lammps_test(test_lammps_jkr TIMEOUT 300 LABELS "dissipation;mpi" PROCESSORS 2)
  # compute dissipation/atom and dissipation/local (tests/liggghts/test_dissipation_atom.py's cases)
  friction_lammps_test(test_lammps_dissipation_atom_sums SCRIPT test_lammps_dissipation_atom ARGS sums TIMEOUT 300
                       LABELS "dissipation;peratom;mpi" PROCESSORS 2)
  friction_lammps_test(test_lammps_dissipation_atom_sums_newton SCRIPT test_lammps_dissipation_atom
                       ARGS --newton on sums TIMEOUT 300 LABELS "dissipation;peratom;mpi" PROCESSORS 2)
  friction_lammps_test(test_lammps_dissipation_atom_wall SCRIPT test_lammps_dissipation_atom ARGS wall TIMEOUT 300
                       LABELS "dissipation;peratom;walls")
  friction_lammps_test(test_lammps_dissipation_atom_misuse SCRIPT test_lammps_dissipation_atom ARGS misuse
                       TIMEOUT 300 LABELS "dissipation;peratom;input")
  # fix wall/gran and wall/gran/region walls with each classic law: forces as LAMMPS', the energy balance
  foreach(case "pour;hooke" "pour;hooke/history" "pour;hertz/history" "shaker;hooke/history" "drum;hertz/history"
          "drum;hooke" "pour;hooke/history;hybrid" "pour;hooke;hybrid" "pour;hertz/history;freeze"
          "shaker;hooke;limit_damping"
          # pair_style granular and fix wall/gran granular walls (test_lammps_walls.py's GRANULAR sets)
          "pour;granular/hooke_linear" "pour;granular/hooke_nohistory" "pour;granular/hertz_material_mindlin"
          "pour;granular/hertz_rolling_twisting" "drum;granular/dmt_rescale_force"
          "shaker;granular/hertz_material_mindlin;limit_damping" "pour;granular/hooke_linear;hybrid"
          "pour;granular/hertz_rolling_twisting;freeze" "pour;granular/hooke_linear;hybrid_none")
    string(REPLACE ";" "_" tname "${case}")
    string(REPLACE "/" "_" tname "${tname}")
    friction_lammps_test(test_lammps_walls_${tname} SCRIPT test_lammps_walls ARGS ${case} TIMEOUT 600
                         LABELS "dissipation;wall;mpi" PROCESSORS 2)
  endforeach()
  # keeps the LAMMPS benchmark program working on a tiny case (no timing is asserted)
  add_test(NAME benchmark_lammps_overhead_smoke COMMAND ${FRICTION_PYTHON} ${CMAKE_SOURCE_DIR}/benchmarks/lammps_overhead.py
           --grains 400 --hd 6 --steps 200 --rounds 1 --quick-pack)
  set_tests_properties(benchmark_lammps_overhead_smoke PROPERTIES
    ENVIRONMENT "FRICTION_LAMMPS_EXE=$<TARGET_FILE:lammps-friction>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;${FRICTION_PY_ENV}"
    TIMEOUT 600 LABELS "lammps;bench;slow" PROCESSORS 2)  # --ranks 1,2
  # the same packing on both engines (skipped without LIGGGHTS)
  friction_lammps_test(test_cross_engine TIMEOUT 2400 LABELS "dissipation;statistical;slow" PROCESSORS 2 PACKINGS)
  # the same with LAMMPS' pair_style granular (hertz, viscoelastic, mindlin: the paper's law)
  friction_lammps_test(test_cross_engine_granular SCRIPT test_cross_engine ARGS granular TIMEOUT 2400
                       LABELS "dissipation;statistical;slow" PROCESSORS 2 PACKINGS)
  # the same with a law from material parameters on both (LIGGGHTS model hertz, LAMMPS hertz/material + tsuji + mindlin)
  friction_lammps_test(test_cross_engine_material SCRIPT test_cross_engine ARGS material TIMEOUT 2400
                       LABELS "dissipation;statistical;slow" PROCESSORS 2 PACKINGS)
  # the `plugin load` route: lammpsplugin_init of the styles library, loaded into a LAMMPS without our styles
  if(LAMMPS_PLUGIN_HEADER_DIR)
    add_executable(lammps-plugin-load lammps/plugin_load.cpp)
    target_include_directories(lammps-plugin-load SYSTEM PRIVATE ${LAMMPS_PLUGIN_HEADER_DIR} ${LAMMPS_EXTRA_INCLUDE_DIR})
    target_link_libraries(lammps-plugin-load PRIVATE LAMMPS::lammps MPI::MPI_CXX ${CMAKE_DL_LIBS})
    set_target_properties(lammps-plugin-load PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
    friction_lammps_test(test_lammps_plugin TIMEOUT 600 LABELS "plugin;mpi" PROCESSORS 2)
    set_property(TEST test_lammps_plugin APPEND PROPERTY ENVIRONMENT
                 "FRICTION_LAMMPS_PLUGIN_LOADER=$<TARGET_FILE:lammps-plugin-load>;FRICTION_LAMMPS_STYLES_LIB=$<TARGET_FILE:friction_lammps_styles>")
  endif()
else()
  add_test(NAME lammps_not_built COMMAND ${CMAKE_COMMAND} -E echo "LAMMPS (liblammps-dev and the headers of tools/install-deps.sh) not found: the LAMMPS tests are skipped")
  set_tests_properties(lammps_not_built PROPERTIES LABELS lammps SKIP_REGULAR_EXPRESSION "skipped")
endif()

# Scheduling hints for a run without CTest's own record of the times (a fresh build, CI): the longest
# first, so that the tests that take both cores are not all left for the end (seconds, 2026-12-22).
foreach(t_cost test_wall_servo_steady_I0.01:120 test_cross_engine:100 test_cross_engine_granular:100 test_cross_engine_material:100 test_hard_long:60 test_momentum_balance:60
        test_wall_servo_steady_I0.3:25 test_shear_checks:20 test_sweep:20 test_tutorials:20 test_dissipation_shear_I0.1:18
        test_valgrind:15 benchmark_scaling_smoke:14 test_misuse:12 benchmark_speed_error_smoke:12 test_hard_stiffness:12)
  string(REPLACE ":" ";" t_cost ${t_cost})
  list(GET t_cost 0 t)
  list(GET t_cost 1 cost)
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES COST ${cost})
  endif()
endforeach()

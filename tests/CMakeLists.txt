find_package(GTest REQUIRED)
add_executable(core_tests
  core/test_arg_parse.cpp
  core/test_pressure_servo.cpp
  core/test_dissipation_args.cpp
  core/test_contact_power.cpp
  core/test_hertz_history_contact.cpp
  core/test_contact_laws.cpp
  core/test_lammps_hertz_history.cpp
  core/test_wall_contact.cpp
  core/test_friction_law.cpp
  core/test_running_stats.cpp
  core/test_restitution.cpp
  core/test_timestep_guard.cpp
  core/test_layer_geometry.cpp
  core/test_kinetic_stress.cpp
  core/test_dissipation_sample.cpp)
target_link_libraries(core_tests PRIVATE friction_core GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(core_tests PROPERTIES LABELS core)

# Integration tests: LIGGGHTS runs of liggghts-friction, checked by Python
# scripts (Debian's /usr/bin/python3, which sees apt's numpy).
set(FRICTION_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with Debian's modules")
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
    ENVIRONMENT "FRICTION_EXE=$<TARGET_FILE:liggghts-friction>;FRICTION_RESTITUTION=$<TARGET_FILE:friction-restitution>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;FRICTION_TOOLS=${CMAKE_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
  friction_test_properties(${name} "${T_PACKINGS}" "${T_PROCESSORS}" "${T_RESOURCE_LOCK}")
endfunction()
# Fixture `packings`: the cells several tests pack with the same parameters
# (tests/liggghts/cells.py), packed once on one rank into build/tests/packings
# (kept while the executables and inputs/ are unchanged). A test run alone
# (ctest -R) brings the fixture with it; the scripts run by hand pack as before.
if(TARGET liggghts-friction)
  add_test(NAME packings COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/liggghts/pack_cells.py)
  set(env "FRICTION_EXE=$<TARGET_FILE:liggghts-friction>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;FRICTION_PACKINGS=${FRICTION_PACKINGS};PYTHONDONTWRITEBYTECODE=1")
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
# Tutorial-style scenes with fix wall/gran walls: the energy balance on 1 and 2 ranks.
foreach(scene packing drum)
  friction_liggghts_test(test_tutorial_walls_${scene} SCRIPT test_tutorial_walls ARGS ${scene} TIMEOUT 1500
                         LABELS "dissipation;laws;walls;mpi" PROCESSORS 2)
endforeach()
friction_liggghts_test(test_misuse TIMEOUT 900 LABELS "dissipation;wall;input" PROCESSORS 2 PACKINGS)
friction_liggghts_test(test_deform_ghosts TIMEOUT 900 LABELS "dissipation;mpi" PROCESSORS 2)
friction_liggghts_test(test_shear_checks TIMEOUT 900 LABELS "input;scene" PROCESSORS 2)
friction_liggghts_test(test_restitution TIMEOUT 300 LABELS "restitution")
friction_liggghts_test(test_restitution_bad_input SCRIPT test_restitution ARGS bad_input TIMEOUT 300 LABELS "restitution;input")
friction_liggghts_test(test_sweep TIMEOUT 900 LABELS "sweep" PROCESSORS 2)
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
add_test(NAME test_fits COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_fits.py)
set_tests_properties(test_fits PROPERTIES ENVIRONMENT "FRICTION_TOOLS=${CMAKE_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1"
                     TIMEOUT 300 LABELS "tools")
add_test(NAME test_decumulate COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_decumulate.py)
set_tests_properties(test_decumulate PROPERTIES ENVIRONMENT "FRICTION_TOOLS=${CMAKE_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1"
                     TIMEOUT 300 LABELS "tools;sweep")
add_test(NAME test_sweep_files COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_sweep_files.py)
set_tests_properties(test_sweep_files PROPERTIES ENVIRONMENT "FRICTION_TOOLS=${CMAKE_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1"
                     TIMEOUT 300 LABELS "tools;sweep")
add_test(NAME test_sweep_input COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_sweep_input.py)
set_tests_properties(test_sweep_input PROPERTIES ENVIRONMENT "FRICTION_TOOLS=${CMAKE_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1"
                     TIMEOUT 600 LABELS "tools;sweep;input")
add_test(NAME test_figures COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_figures.py)
set_tests_properties(test_figures PROPERTIES
  ENVIRONMENT "FRICTION_TOOLS=${CMAKE_SOURCE_DIR}/tools;FRICTION_RESTITUTION=$<TARGET_FILE:friction-restitution>;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg"
  TIMEOUT 300 LABELS "tools")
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
    ENVIRONMENT "FRICTION_EXE=$<TARGET_FILE:liggghts-friction>;FRICTION_RESTITUTION=$<TARGET_FILE:friction-restitution>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;PYTHONDONTWRITEBYTECODE=1"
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
# conveyor: a moving mesh belt) and the laws it refuses stop with the ERROR naming them.
if(TARGET liggghts-friction AND EXISTS /usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public)
  add_test(NAME test_tutorials COMMAND ${FRICTION_PYTHON} ${CMAKE_SOURCE_DIR}/tools/tutorials.py
           --only packing,movingMeshGran,conveyor,cohesion,hysteresis --cap 5000 --window 500 --check 0.01
           --work ${CMAKE_CURRENT_BINARY_DIR}/tutorials)
  set_tests_properties(test_tutorials PROPERTIES
    ENVIRONMENT "FRICTION_EXE=$<TARGET_FILE:liggghts-friction>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 900 LABELS "dissipation;laws;walls;tools")
endif()
add_test(NAME test_engine_output COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_engine_output.py)
set_tests_properties(test_engine_output PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 60 LABELS "tools")
add_test(NAME test_columns COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_columns.py)
set_tests_properties(test_columns PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 120 LABELS "tools;docs")
add_test(NAME test_paper_table COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_paper_table.py)
set_tests_properties(test_paper_table PROPERTIES ENVIRONMENT "FRICTION_TOOLS=${CMAKE_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg"
                     TIMEOUT 120 LABELS "tools")
foreach(t test_friction_measures test_balance_drift test_compare_presets test_breathing)
  add_test(NAME ${t} COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/${t}.py)
  set_tests_properties(${t} PROPERTIES ENVIRONMENT "FRICTION_TOOLS=${CMAKE_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1"
                       TIMEOUT 120 LABELS "tools")
endforeach()
add_test(NAME test_doc_blocks COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_doc_blocks.py)
set_tests_properties(test_doc_blocks PROPERTIES ENVIRONMENT "FRICTION_TOOLS=${CMAKE_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg"
                     TIMEOUT 120 LABELS "tools;docs")
add_test(NAME test_sweep_state COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_sweep_state.py)
set_tests_properties(test_sweep_state PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 120 LABELS "tools;sweep")

# LAMMPS runs of lammps-friction (tests/lammps/, label lammps), checked by
# Python scripts like the LIGGGHTS ones; without LAMMPS one skipped test says so.
function(friction_lammps_test name)
  cmake_parse_arguments(T "PACKINGS" "TIMEOUT;SCRIPT;PROCESSORS" "ARGS;LABELS;RESOURCE_LOCK" ${ARGN})
  if(NOT T_SCRIPT)
    set(T_SCRIPT ${name})
  endif()
  add_test(NAME ${name} COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lammps/${T_SCRIPT}.py ${T_ARGS})
  set(env "FRICTION_LAMMPS_EXE=$<TARGET_FILE:lammps-friction>;FRICTION_LAMMPS_CHECK=$<TARGET_FILE:lammps-friction-check>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;FRICTION_TOOLS=${CMAKE_SOURCE_DIR}/tools;PYTHONDONTWRITEBYTECODE=1")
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
  # keeps the LAMMPS benchmark program working on a tiny case (no timing is asserted)
  add_test(NAME benchmark_lammps_overhead_smoke COMMAND ${FRICTION_PYTHON} ${CMAKE_SOURCE_DIR}/benchmarks/lammps_overhead.py
           --grains 400 --hd 6 --steps 200 --rounds 1 --quick-pack)
  set_tests_properties(benchmark_lammps_overhead_smoke PROPERTIES
    ENVIRONMENT "FRICTION_LAMMPS_EXE=$<TARGET_FILE:lammps-friction>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600 LABELS "lammps;bench;slow" PROCESSORS 2)  # --ranks 1,2
  # the same packing on both engines (skipped without LIGGGHTS)
  friction_lammps_test(test_cross_engine TIMEOUT 2400 LABELS "dissipation;statistical;slow" PROCESSORS 2 PACKINGS)
else()
  add_test(NAME lammps_not_built COMMAND ${CMAKE_COMMAND} -E echo "LAMMPS (liblammps-dev and the headers of tools/install-deps.sh) not found: the LAMMPS tests are skipped")
  set_tests_properties(lammps_not_built PROPERTIES LABELS lammps SKIP_REGULAR_EXPRESSION "skipped")
endif()

# Scheduling hints for a run without CTest's own record of the times (a fresh build, CI): the longest
# first, so that the tests that take both cores are not all left for the end (seconds, 2026-12-22).
foreach(t_cost test_wall_servo_steady_I0.01:120 test_cross_engine:100 test_hard_long:60 test_momentum_balance:60
        test_wall_servo_steady_I0.3:25 test_shear_checks:20 test_sweep:20 test_tutorials:20 test_dissipation_shear_I0.1:18
        test_valgrind:15 benchmark_scaling_smoke:14 test_misuse:12 benchmark_speed_error_smoke:12 test_hard_stiffness:12)
  string(REPLACE ":" ";" t_cost ${t_cost})
  list(GET t_cost 0 t)
  list(GET t_cost 1 cost)
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES COST ${cost})
  endif()
endforeach()

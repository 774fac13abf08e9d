find_package(GTest REQUIRED)
add_executable(core_tests
  core/test_arg_parse.cpp
  core/test_pressure_servo.cpp)
target_link_libraries(core_tests PRIVATE friction_core GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(core_tests PROPERTIES LABELS core)

# Integration tests: LIGGGHTS runs of liggghts-friction, checked by Python
# scripts (Debian's /usr/bin/python3, which sees apt's numpy).
set(FRICTION_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with Debian's modules")
function(friction_liggghts_test name)
  cmake_parse_arguments(T "" "TIMEOUT;LABELS" "" ${ARGN})
  add_test(NAME ${name} COMMAND ${FRICTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/liggghts/${name}.py)
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "FRICTION_EXE=$<TARGET_FILE:liggghts-friction>;FRICTION_INPUTS=${CMAKE_SOURCE_DIR}/inputs;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
endfunction()
friction_liggghts_test(test_wall_bad_input TIMEOUT 600 LABELS "wall;input")

find_package(GTest REQUIRED)
add_executable(core_tests
  core/test_arg_parse.cpp
  core/test_pressure_servo.cpp)
target_link_libraries(core_tests PRIVATE friction_core GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(core_tests PROPERTIES LABELS core)

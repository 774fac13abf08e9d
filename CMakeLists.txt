cmake_minimum_required(VERSION 3.16)
project(liggghts_friction LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)

option(FRICTION_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(FRICTION_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
# The engines: each one found is built; at least one is needed.
find_package(LIGGGHTS)                # cmake/FindLIGGGHTS.cmake
find_package(LAMMPS CONFIG QUIET)     # Debian's liblammps-dev
set(FRICTION_HAVE_LAMMPS FALSE)
if(LAMMPS_FOUND)
  include(LAMMPSExtraHeaders)         # fmt/*.h, fix_neigh_history.h from tools/install-deps.sh
  if(LAMMPS_EXTRA_HEADERS_OK)
    set(FRICTION_HAVE_LAMMPS TRUE)
    message(STATUS "LAMMPS ${LAMMPS_VERSION}: building lammps-friction (extra headers ${LAMMPS_EXTRA_INCLUDE_DIR})")
  else()
    message(WARNING "LAMMPS ${LAMMPS_VERSION} is installed but lammps-friction is not built: ${LAMMPS_EXTRA_HEADERS_WHY}")
  endif()
endif()
if(NOT LIGGGHTS_FOUND AND NOT FRICTION_HAVE_LAMMPS)
  message(FATAL_ERROR "neither LIGGGHTS (libliggghts-dev) nor LAMMPS (liblammps-dev) was found: run tools/install-deps.sh")
endif()

# Engine-independent physics: no LIGGGHTS headers here.
add_library(friction_core STATIC
  src/core/arg_parse.cpp
  src/core/pressure_wall_args.cpp
  src/core/pressure_servo.cpp
  src/core/dissipation_args.cpp
  src/core/contact_law.cpp
  src/core/lammps_gran_classic.cpp
  src/core/lammps_granular.cpp
  src/core/friction_law.cpp
  src/core/running_stats.cpp
  src/core/contact_power.cpp
  src/core/contact_rates_split.cpp
  src/core/restitution.cpp
  src/core/timestep_guard.cpp
  src/core/layer_geometry.cpp
  src/core/kinetic_stress.cpp
  src/core/dissipation_sample.cpp
  src/core/dissipation_profile.cpp
  src/core/dissipation_statistics.cpp
  src/core/output_layout.cpp
  src/core/sample_sums.cpp
  src/core/pressure_wall_outputs.cpp
  src/core/force_check.cpp)
target_include_directories(friction_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(friction_core PRIVATE -Wall -Wextra)
set_target_properties(friction_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The styles' adapters use the API LIGGGHTS 3.8 and LAMMPS share and are
# compiled once per engine; what differs (the Compute constructor, the pair
# style and its contact law, ghost communication, registration) is in each
# engine's directory.
set(FRICTION_ADAPTER_SOURCES
  src/fix_pressure_wall/fix_pressure_wall.cpp
  src/compute_dissipation/compute_dissipation.cpp
  src/compute_dissipation/dissipation_sample_pass.cpp
  src/compute_dissipation/dissipation_timestep.cpp
  src/compute_dissipation/dissipation_force_check.cpp
  src/compute_dissipation/dissipation_rates_output.cpp
  src/compute_dissipation/dissipation_ledger.cpp
  src/compute_dissipation/fix_dissipation_sampler.cpp)

# friction_engine(EXE LIB ENGINE_TARGET SOURCES...): the styles of one engine as
# library LIB (for programs that embed the engine) and its driver EXE.
function(friction_engine exe lib engine)
  add_library(${lib} SHARED ${FRICTION_ADAPTER_SOURCES} ${ARGN})
  target_include_directories(${lib} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${lib} PUBLIC friction_core ${engine} MPI::MPI_CXX)
  target_compile_options(${lib} PRIVATE -Wall)
  add_executable(${exe} src/main.cpp)
  target_link_libraries(${exe} PRIVATE ${lib})
  set_target_properties(${exe} PROPERTIES BUILD_RPATH "$<TARGET_FILE_DIR:${lib}>")
endfunction()

if(LIGGGHTS_FOUND)
  # src/liggghts/ and src/register_styles.cpp: what is LIGGGHTS' own; the model
  # settings reader sees LIGGGHTS' contact model headers through the style
  # lists of src/liggghts/model_styles (not installed by Debian)
  friction_engine(liggghts-friction friction_styles LIGGGHTS::LIGGGHTS
                  src/liggghts/dissipation_seam_liggghts.cpp src/liggghts/dissipation_wall_pass_liggghts.cpp
                  src/liggghts/contact_model_settings_liggghts.cpp
                  src/liggghts/ledger_models_liggghts.cpp
                  src/register_styles.cpp)
  set_source_files_properties(src/liggghts/contact_model_settings_liggghts.cpp PROPERTIES
                              INCLUDE_DIRECTORIES ${CMAKE_SOURCE_DIR}/src/liggghts/model_styles)
endif()
if(FRICTION_HAVE_LAMMPS)
  # src/lammps/: what is LAMMPS' own, and its registration
  friction_engine(lammps-friction friction_lammps_styles LAMMPS::lammps
                  src/lammps/dissipation_seam_lammps.cpp src/lammps/dissipation_wall_pass_lammps.cpp
                  src/lammps/register_styles_lammps.cpp)
  target_include_directories(friction_lammps_styles SYSTEM PUBLIC ${LAMMPS_EXTRA_INCLUDE_DIR})
  if(LAMMPS_PLUGIN_HEADER_DIR)  # the lammpsplugin_init entry point (`plugin load` of a LAMMPS with PLUGIN)
    target_include_directories(friction_lammps_styles SYSTEM PRIVATE ${LAMMPS_PLUGIN_HEADER_DIR})
    target_compile_definitions(friction_lammps_styles PRIVATE FRICTION_LAMMPS_PLUGIN="${LAMMPS_VERSION_STRING}")
  else()
    message(STATUS "lammpsplugin.h not found (tools/install-deps.sh): libfriction_lammps_styles.so without lammpsplugin_init")
  endif()
endif()

# Restitution of the contact law (binary head-on collision), for choosing gamma_n.
add_executable(friction-restitution src/tools/restitution_main.cpp)
target_link_libraries(friction-restitution PRIVATE friction_core)

enable_testing()
add_subdirectory(tests)

# libFuzzer target over the parsers (clang only): cmake -DFRICTION_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
option(FRICTION_FUZZ "Build the libFuzzer target fuzz_args (needs clang)" OFF)
if(FRICTION_FUZZ)
  add_executable(fuzz_args tests/fuzz/fuzz_args.cpp)
  target_compile_options(fuzz_args PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_args PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_args PRIVATE friction_core)
  target_compile_options(friction_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  # a 60 s fuzzing run from the seed corpus (copied: libFuzzer adds to it)
  add_test(NAME fuzz_args_60s COMMAND sh -c "rm -rf fuzz-corpus && cp -r ${CMAKE_SOURCE_DIR}/tests/fuzz/corpus fuzz-corpus && $<TARGET_FILE:fuzz_args> fuzz-corpus -max_total_time=60 -max_len=256 -timeout=5")
  set_tests_properties(fuzz_args_60s PROPERTIES TIMEOUT 300 LABELS "fuzz")
endif()

cmake_minimum_required(VERSION 3.25)
project(hydestoc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra)

# One fixed instruction set for the whole build, recorded in every policy:
# results are deterministic per build configuration, and a fixed level (never
# -march=native or detection) keeps the code a build runs the same on every
# processor that has the level.
# The default, x86-64-v3 (AVX2, FMA), is what DDPG's dense products want;
# x86-64 is the baseline, the compiler's own default, for any x86-64.
set(HYDESTOC_ISA "x86-64-v3" CACHE STRING "Instruction set of the whole build: x86-64, x86-64-v2, x86-64-v3 or x86-64-v4")
set_property(CACHE HYDESTOC_ISA PROPERTY STRINGS x86-64 x86-64-v2 x86-64-v3 x86-64-v4)
if(HYDESTOC_ISA STREQUAL "")
  # A build folder configured when the default was the compiler's own.
  message(STATUS "HYDESTOC_ISA was empty (the baseline, the old default): now x86-64-v3")
  set(HYDESTOC_ISA "x86-64-v3" CACHE STRING "" FORCE)
endif()
set(isa_needs_x86-64 "")
set(isa_needs_x86-64-v2 ssse3 sse4_1 sse4_2 popcnt)
set(isa_needs_x86-64-v3 ${isa_needs_x86-64-v2} avx avx2 fma bmi1 bmi2 f16c movbe)
set(isa_needs_x86-64-v4 ${isa_needs_x86-64-v3} avx512f avx512bw avx512cd avx512dq avx512vl)
if(NOT DEFINED isa_needs_${HYDESTOC_ISA})
  message(FATAL_ERROR "HYDESTOC_ISA='${HYDESTOC_ISA}': expected x86-64, x86-64-v2, x86-64-v3 or x86-64-v4")
endif()
file(READ /proc/cpuinfo cpuinfo)
foreach(flag IN LISTS isa_needs_${HYDESTOC_ISA})
  if(NOT cpuinfo MATCHES " ${flag}[ \n]")
    message(FATAL_ERROR "HYDESTOC_ISA=${HYDESTOC_ISA}, but this processor lacks ${flag}: "
      "configure a lower level, e.g. -DHYDESTOC_ISA=x86-64 (the baseline, for any x86-64; "
      "other bits than the default build)")
  endif()
endforeach()
# The baseline adds no flag, so its bits are those of the compiler's default.
if(NOT HYDESTOC_ISA STREQUAL "x86-64")
  add_compile_options(-march=${HYDESTOC_ISA})
endif()

# libFuzzer targets with ASan and UBSan (tests/fuzz): a build of its own,
# made by tests/fuzz/run_fuzzers.sh with clang; every library is
# instrumented for it.
option(HYDESTOC_FUZZ "Build the libFuzzer targets (clang, ASan, UBSan) of tests/fuzz" OFF)
if(HYDESTOC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HYDESTOC_FUZZ=ON needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The Python module (tuning/python) links the same static libraries as the
# tools, so they are position-independent; no semantic interposition keeps
# the code generated for them as without -fPIC.
option(HYDESTOC_BUILD_PYTHON "Build the Python module (pybind11, Debian's python3)" ON)
if(HYDESTOC_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE)
    # Debian's, with its numpy: the python3 first on PATH may be another.
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

# Imported targets are directory-scoped, so every dependency is found here.
find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(Ceres 2.1 REQUIRED CONFIG)
find_package(spdlog REQUIRED CONFIG)
find_package(CycloneDDS 0.10 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED)  # Boost.Math: the statistical distributions
find_package(yaml-cpp REQUIRED CONFIG)
find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
# mpirun -np N: the MPI farm (components/campaign/mpi_farm.h) with Open MPI
# (Debian's libopenmpi-dev) when it is there (HYDESTOC_MPI=OFF builds
# without it).
option(HYDESTOC_MPI "Build hydestoc-ga with MPI when MPI is found" ON)
if(HYDESTOC_MPI)
  find_package(MPI COMPONENTS C QUIET)
  if(NOT MPI_C_FOUND)
    message(STATUS "MPI not found: hydestoc-ga without mpirun support")
  endif()
endif()
if(NOT CLI11_FOUND)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

# Debian builds Simbody without NDEBUG and a Simbody header adds data members
# under #ifndef NDEBUG: every file that includes Simbody must see NDEBUG
# undefined, or realizeTopology() crashes. Simbody 3.7's index types also
# make operator== ambiguous under C++20's rewritten comparisons, so the one
# library that includes Simbody (kept behind a pimpl) compiles as C++17
# (sim/CMakeLists.txt). Link Simbody only through this target.
add_library(simbody_debian INTERFACE)
target_link_libraries(simbody_debian INTERFACE SimTKsimbody)
target_compile_options(simbody_debian INTERFACE -UNDEBUG)

# The tests and benchmarks need GoogleTest and google-benchmark; a user's
# build of the tools alone needs neither.
option(HYDESTOC_BUILD_TESTS "Build the tests and the benchmarks" ON)
if(HYDESTOC_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED CONFIG)
  find_package(benchmark REQUIRED CONFIG)
  enable_testing()
  include(GoogleTest)
endif()

# What a build is, in a tool's --version and a policy's provenance: a
# policy's bits depend on it.
set(HYDESTOC_BUILD_DESCRIPTION "g++ ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE} isa=${HYDESTOC_ISA}")

add_subdirectory(idl)
add_subdirectory(sim)
add_subdirectory(components)
add_subdirectory(tuning)
if(HYDESTOC_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# cmake --install: the tools into bin/, the shipped configuration (and its
# policies) into share/hydestoc/config, where an installed tool looks for it
# (sim/base/config_dir.h), and the launch scripts. cpack -G DEB packs the
# same.
list(TRANSFORM hydestoc_guidance_sources PREPEND hydestoc- OUTPUT_VARIABLE hydestoc_source_nodes)
install(TARGETS
  hydestoc-mc hydestoc-sim hydestoc-compare hydestoc-merge hydestoc-clock
  hydestoc-dynamics hydestoc-sensor hydestoc-wind hydestoc-pid ${hydestoc_source_nodes}
  hydestoc-arbiter hydestoc-ctl hydestoc-record hydestoc-replay
  hydestoc-policy hydestoc-train hydestoc-pidfit hydestoc-hswitch hydestoc-report hydestoc-ga
  hydestoc-crossval hydestoc-learncheck
  RUNTIME DESTINATION bin)
install(DIRECTORY config/ DESTINATION share/hydestoc/config)
# The launch scripts, run as `hydestoc SCRIPT` (launch/hydestoc): installed,
# they find the tools in bin/ and write run folders under ./runs.
install(PROGRAMS launch/hydestoc DESTINATION bin)
install(PROGRAMS
  launch/common.sh launch/credentials.sh launch/demo.sh launch/down.sh
  launch/fit_hydestoc_gains.sh launch/ga_check.sh launch/montecarlo.sh launch/over_rigs.sh launch/report.sh
  launch/reproduce_policy.sh launch/soak.sh launch/swap.sh launch/tables.sh
  launch/train_seeds.sh launch/up.sh
  DESTINATION share/hydestoc/launch)
install(FILES launch/sets.conf DESTINATION share/hydestoc/launch)
install(FILES README.md DESTINATION share/doc/hydestoc)

# The CMake package for programs that embed the local rig, the guidance
# laws and the trainer: find_package(hydestoc CONFIG) gives hydestoc::rig
# (the local rig), hydestoc::campaign (its campaigns' options and files),
# hydestoc::training, hydestoc::ga (the reward-shaping search), ... and
# hydestoc_CONFIG_DIR (the shipped configuration). The DDS layer stays the
# nodes' own.
set(hydestoc_exported base tool vehicle simbody_model sim guidance components ${hydestoc_guidance_sources}
  source_registry rig campaign training ga)
foreach(name ${hydestoc_exported})
  set_target_properties(hydestoc_${name} PROPERTIES EXPORT_NAME ${name})
  list(APPEND hydestoc_exported_targets hydestoc_${name})
endforeach()
install(TARGETS ${hydestoc_exported_targets} simbody_debian EXPORT hydestocTargets
  ARCHIVE DESTINATION lib)
install(DIRECTORY sim components tuning DESTINATION include/hydestoc
  FILES_MATCHING PATTERN "*.h"
  PATTERN "bus" EXCLUDE PATTERN "clock" EXCLUDE PATTERN "ctl" EXCLUDE PATTERN "python" EXCLUDE)
install(EXPORT hydestocTargets NAMESPACE hydestoc:: DESTINATION lib/cmake/hydestoc)
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/hydestocConfig.cmake CONTENT [=[
include(CMakeFindDependencyMacro)
find_dependency(Simbody 3.7 CONFIG)
find_dependency(Eigen3 3.4 CONFIG)
find_dependency(Ceres 2.1 CONFIG)
find_dependency(spdlog CONFIG)
find_dependency(yaml-cpp CONFIG)
find_dependency(CLI11 CONFIG)
find_dependency(nlohmann_json 3.11 CONFIG)
include("${CMAKE_CURRENT_LIST_DIR}/hydestocTargets.cmake")
get_filename_component(hydestoc_CONFIG_DIR "${CMAKE_CURRENT_LIST_DIR}/../../../share/hydestoc/config" ABSOLUTE)
]=] @ONLY)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/hydestocConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/hydestocConfig.cmake ${CMAKE_BINARY_DIR}/hydestocConfigVersion.cmake
  DESTINATION lib/cmake/hydestoc)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hydestoc)
set(CPACK_PACKAGE_CONTACT "hydestoc developers <hydestoc@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Landing guidance of a reusable rocket stage: PID, DDPG, HYDESTOC, MPC on a Simbody vehicle, over Cyclone DDS")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox, openssl, python3, python3-numpy")  # the reports' plots; DDS Security's keys; the Python package
include(CPack)

cmake_minimum_required(VERSION 3.25)
project(sphysics-c VERSION 0.1.0 DESCRIPTION "Smoothed Particle Hydrodynamics, SPHysics-compatible"
        LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SPH_WERROR "Treat compiler warnings as errors" OFF)
option(SPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer harnesses of the readers (tests/fuzz/fuzz_tests.cmake, label fuzz)
option(SPH_FUZZ "Build the fuzzing harnesses of the file readers (needs clang)" OFF)
if(SPH_FUZZ AND NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPH_FUZZ=ON needs clang (libFuzzer), but the C compiler is "
                      "${CMAKE_C_COMPILER_ID} (${CMAKE_C_COMPILER}). Configure a new build "
                      "directory with -DCMAKE_C_COMPILER=clang (Debian 12: sudo apt-get "
                      "install clang libclang-rt-14-dev).")
endif()

add_compile_definitions(_POSIX_C_SOURCE=200809L)
# -ffp-contract=off: no fused multiply-add, so results match the legacy
# single-rounding arithmetic on every target (GENERATOR_SPEC.md §1.2).
# -fno-math-errno: sqrt need not set errno (nothing reads it), so the pair
# pass can use the vector square root; the results are the same.
add_compile_options(-Wall -Wextra -Wundef -Wshadow -Wstrict-prototypes -ffp-contract=off
                    -fno-math-errno)
# clang warns where it declines an `omp simd` loop (the pair terms, the
# stages): the loops are right either way, and the warning must not stop a
# -Werror build
if(CMAKE_C_COMPILER_ID MATCHES "Clang")
  add_compile_options(-Wno-pass-failed)
endif()
# The pair pass is vectorised (pair_batch.h); the host's vector width makes
# it about 1.2x faster than baseline x86-64 SSE2, with identical results
# (IEEE square root and division are correctly rounded at any width, and
# no fused multiply-add is allowed). Turn off to build binaries for other
# machines.
option(SPH_NATIVE "Compile for the host CPU's instruction set (-march=native)" ON)
if(SPH_NATIVE)
  include(CheckCCompilerFlag)
  check_c_compiler_flag(-march=native SPH_HAVE_MARCH_NATIVE)
  if(SPH_HAVE_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()
if(SPH_WERROR)
  add_compile_options(-Werror)
endif()
if(CMAKE_C_COMPILER_ID MATCHES "Clang")
  # clang reports an "omp simd" loop it could not vectorize as a warning;
  # it is a missed optimisation, not a defect (the fuzzing build is clang)
  add_compile_options(-Wno-pass-failed)
endif()
if(SPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# version and git revision, stamped into every tool's --version
set(SPH_GIT_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD
                  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE SPH_GIT_REVISION
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT SPH_GIT_REVISION)
    set(SPH_GIT_REVISION "unknown")
  endif()
endif()
configure_file(formats/sph_version.h.in ${CMAKE_BINARY_DIR}/generated/sph_version.h @ONLY)
add_library(sphversion INTERFACE)
target_include_directories(sphversion INTERFACE ${CMAKE_BINARY_DIR}/generated)

include(CTest)

# HDF5 run files (formats/io_h5.c; Debian libhdf5-dev)
find_package(HDF5 REQUIRED COMPONENTS C)

add_subdirectory(formats)
add_subdirectory(sphgen)
add_subdirectory(sphsolve)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

cmake_minimum_required(VERSION 3.25)
project(nsnt VERSION 0.1.0 LANGUAGES C CXX)

# What this build makes. The firmware core and the HAL interface always build;
# the host parts need Eigen and yaml-cpp (scripts/nsnt.sh installs them).
option(NSNT_BUILD_HOST_SIM "Build the host simulator (nsnt-sim)" ON)
option(NSNT_BUILD_TESTS "Build the ctest suite" ON)
# NSNT_SANITIZE (ASan + UBSan) and NSNT_FUZZ (libFuzzer targets): cmake/NsntSanitize.cmake.

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(NsntWarnings)
include(NsntSanitize) # sanitizer and fuzzing builds (NSNT_SANITIZE, NSNT_FUZZ)
include(NsntConfigGen) # firmware configurations generated from scenarios
include(NsntLcm)   # LCM message types and the venv's liblcm (docs/lcm.md)

# The nsnt Python package (python/, docs/python.md). Off by default under the
# sanitizers and libFuzzer: an instrumented module does not load into a plain
# interpreter.
if(NSNT_SANITIZE OR NSNT_FUZZ)
  set(NSNT_BUILD_PYTHON_DEFAULT OFF)
else()
  set(NSNT_BUILD_PYTHON_DEFAULT ON)
endif()
option(NSNT_BUILD_PYTHON "Build the nsnt Python module (needs NSNT_BUILD_HOST_SIM and pybind11)"
       ${NSNT_BUILD_PYTHON_DEFAULT})

# The configurations generated from scenario files need nsnt-config-gen,
# which is built with the host simulator (the scenario parser) or given as a
# program built elsewhere. Without either, the core, the backends and their
# unit tests still build; what needs a generated configuration does not.
if(NSNT_BUILD_HOST_SIM OR NSNT_CONFIG_GEN)
  set(NSNT_HAVE_CONFIG_GEN ON)
else()
  set(NSNT_HAVE_CONFIG_GEN OFF)
  message(STATUS "nsnt: no nsnt-config-gen (NSNT_BUILD_HOST_SIM is OFF and NSNT_CONFIG_GEN is not set): "
                 "the generated configurations, the robot configuration, the bench and the tests that use "
                 "them are left out")
endif()

# The trailer cap of this build (firmware/include/nsnt/config.h): every array of
# the core, the host HAL and the simulator is sized by it, so one value for the
# whole tree. The SIL is built for long chains; an image for a robot (ports/,
# the F28335) keeps config.h's default or sets its own N. RAM per N on the
# F28335: bench/README.md.
set(NSNT_MAX_TRAILERS 64 CACHE STRING "Largest number of trailers this build handles (1..)")
if(NOT NSNT_MAX_TRAILERS MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "NSNT_MAX_TRAILERS must be a whole number >= 1, got '${NSNT_MAX_TRAILERS}'")
endif()
add_compile_definitions(NSNT_MAX_TRAILERS=${NSNT_MAX_TRAILERS})

add_subdirectory(firmware)
add_subdirectory(hal)
if(NSNT_HAVE_CONFIG_GEN)
  add_subdirectory(scenarios) # configurations generated from scenario files
  add_subdirectory(bench)
endif()
if(NSNT_BUILD_HOST_SIM)
  add_subdirectory(host_sim)
  if(NSNT_BUILD_PYTHON)
    add_subdirectory(python) # sets NSNT_PYTHON_MODULE_DIR, or NSNT_PYTHON_MODULE_SKIP_REASON
  else()
    set(NSNT_PYTHON_MODULE_SKIP_REASON "NSNT_BUILD_PYTHON is OFF in this build")
  endif()
else()
  set(NSNT_PYTHON_MODULE_SKIP_REASON "NSNT_BUILD_HOST_SIM is OFF in this build")
endif()
if(NSNT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NSNT_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz) # libFuzzer targets and their short ctest runs
endif()
nsnt_sanitizer_exceptions() # cmake/NsntSanitize.cmake

# Freestanding builds of the control core for the Cortex-M boards QEMU
# models: mps2-an386 (Cortex-M4F, hardware single-precision float) with
# cmake/toolchains/arm-none-eabi-cortex-m4f.cmake, mps2-an385 (Cortex-M3, no
# FPU, software float) with cmake/toolchains/arm-none-eabi-cortex-m3.cmake.
# The same sources build for both: no hosted C library (no stdio, no heap:
# -nostdlib, libm only), single precision only (the link map is checked for
# software double routines). EA's configuration is generated from
# scenarios/EA.yaml by the host's nsnt-config-gen. Configure with
#   cmake -S ports/arm_mps2 -B build-m4f -DCMAKE_TOOLCHAIN_FILE=$PWD/cmake/toolchains/arm-none-eabi-cortex-m4f.cmake \
#         -DNSNT_CONFIG_GEN=$PWD/build/host_sim/nsnt-config-gen
#
# Images:
#   nsnt_selftest.elf       the cascade identity and EA closed through the task (tests/cross)
#   nsnt_bench_<core>_n<N>.elf  the 100 Hz task with its estimator on the float or the
#                           fixed-point core (nsnt_control_task_use_core), N = 1, 3, 10, 20
#                           trailers, one marker pair around each step (tests/timing,
#                           bench/qemu_insn)
#   nsnt_pil_m4f.elf        the task in the loop with nsnt-sim's plant (nsnt-sim --pil m4f,
#                           docs/pil.md); Cortex-M4F only
#   qemu_machine.txt        the QEMU board that runs them
cmake_minimum_required(VERSION 3.25)
project(nsnt_arm_mps2 C)

if(NOT NSNT_QEMU_MACHINE OR NOT NSNT_ARM_TARGET)
  message(FATAL_ERROR "ports/arm_mps2: configure with a toolchain file of cmake/toolchains/arm-none-eabi-*.cmake "
                      "(it names the target and its QEMU board)")
endif()
set(NSNT_BENCH_PERIODS 3000 CACHE STRING "Control periods each bench image runs")
set(NSNT_BENCH_SIZES 1 3 10 20) # trailers of the bench images

# The repository whose firmware/ and scenarios/ the images are built from:
# this one by default; another worktree's to count its core with this port.
set(NSNT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. CACHE PATH "Repository of the firmware/ and scenarios/ built")
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/../../cmake)
include(NsntWarnings)
include(NsntConfigGen)
nsnt_generate_config(ea_dir ${NSNT_ROOT}/scenarios/EA.yaml nsnt_ea)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/qemu_machine.txt "${NSNT_QEMU_MACHINE}\n")

# The core, the HAL backend and the runtime, compiled once for every image
# (--gc-sections drops what an image does not call).
file(GLOB_RECURSE NSNT_CORE_SOURCES ${NSNT_ROOT}/firmware/src/*.c) # with any subfolder (fixed/)
add_library(nsnt_port OBJECT
  ${NSNT_CORE_SOURCES}
  startup.c
  semihost.c
  mem.c
  ${ea_dir}/nsnt_ea_scenario.c)
target_include_directories(nsnt_port PUBLIC ${NSNT_ROOT}/firmware/include ${ea_dir} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(nsnt_port PUBLIC "NSNT_ARM_TARGET=\"${NSNT_ARM_TARGET}\"")
target_compile_options(nsnt_port PUBLIC -O2)
nsnt_firmware_warnings(nsnt_port)
# Keep GCC from turning the byte loops of mem.c back into calls to memcpy.
set_source_files_properties(mem.c PROPERTIES COMPILE_OPTIONS -fno-tree-loop-distribute-patterns)

# The self-test's HAL backend, for the images that simulate their own world.
add_library(nsnt_hal_selftest OBJECT hal_selftest.c)
target_link_libraries(nsnt_hal_selftest PRIVATE nsnt_port)
nsnt_firmware_warnings(nsnt_hal_selftest)

# nsnt_port_image(<name> <sources...>): an image linked with the port's
# library, its link map beside it, checked for software double routines.
function(nsnt_port_image name)
  add_executable(${name}.elf ${ARGN})
  nsnt_firmware_warnings(${name}.elf)
  target_link_libraries(${name}.elf PRIVATE nsnt_port m gcc)
  target_link_options(${name}.elf PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld
                      -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
  # The image must not contain software double-precision routines: on the
  # F28335 (TI EABI) a double is a slow 64-bit software type. Checked on the
  # linked image, so it catches a double anywhere, not only in our sources.
  add_custom_command(TARGET ${name}.elf POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:${name}.elf>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_double.cmake
    VERBATIM)
endfunction()

nsnt_port_image(nsnt_selftest selftest_main.c $<TARGET_OBJECTS:nsnt_hal_selftest>)

foreach(core float fixed)
  foreach(n IN LISTS NSNT_BENCH_SIZES)
    set(image nsnt_bench_${core}_n${n})
    nsnt_port_image(${image} bench_main.c bench_markers.c $<TARGET_OBJECTS:nsnt_hal_selftest>)
    target_compile_definitions(${image}.elf PRIVATE NSNT_BENCH_N=${n} NSNT_BENCH_PERIODS=${NSNT_BENCH_PERIODS})
    if(core STREQUAL "fixed")
      target_compile_definitions(${image}.elf PRIVATE NSNT_BENCH_CORE_FIXED=1)
    endif()
  endforeach()
endforeach()

# The PIL image: the task with the HAL of the host's readings (hal_pil.c).
if(NSNT_QEMU_MACHINE STREQUAL "mps2-an386")
  nsnt_port_image(nsnt_pil_m4f pil_main.c pil_wire.c hal_pil.c bench_markers.c)
endif()

# The robot image for the TMS320F28335, built with TI's cl2000 only:
#   cmake -S hal/f28335/target -B build-c2000 \
#         -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/ti-c2000.cmake -DCL2000_ROOT=/path/to/ti-cgt-c2000 \
#         -DNSNT_CONFIG_GEN=$PWD/build/host_sim/nsnt-config-gen [-DNSNT_ROBOT_SCENARIO=scenarios/EA.yaml]
#   cmake --build build-c2000      ->  build-c2000/nsnt_f28335.out
# The controller and estimator configuration is generated from the scenario
# at build time by nsnt-config-gen, a host program: build the host tree first
# (scripts/nsnt.sh build). It cannot be configured on a machine without
# cl2000 (docs/flashing.md).
cmake_minimum_required(VERSION 3.25)
project(nsnt_f28335 C ASM)

if(NOT CMAKE_C_COMPILER_ID STREQUAL "TI")
  message(FATAL_ERROR "hal/f28335/target needs TI's cl2000 (-DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/ti-c2000.cmake)")
endif()

set(NSNT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../..)
list(APPEND CMAKE_MODULE_PATH ${NSNT_ROOT}/cmake)
include(NsntConfigGen)
set(NSNT_ROBOT_SCENARIO ${NSNT_ROOT}/scenarios/EA.yaml CACHE FILEPATH
    "Scenario the robot's controller and estimator configuration is generated from")
get_filename_component(NSNT_ROBOT_SCENARIO ${NSNT_ROBOT_SCENARIO} ABSOLUTE BASE_DIR ${NSNT_ROOT})
nsnt_generate_config(robot_dir ${NSNT_ROBOT_SCENARIO} nsnt_f28_robot)
file(GLOB NSNT_CORE_SOURCES ${NSNT_ROOT}/firmware/src/*.c)
set(F28 ${NSNT_ROOT}/hal/f28335)
add_executable(nsnt_f28335
  ${NSNT_CORE_SOURCES}
  ${F28}/src/wait.c ${F28}/src/clock.c ${F28}/src/pie.c ${F28}/src/gpio.c ${F28}/src/cpu_timer.c
  ${F28}/src/time_us.c ${F28}/src/perf.c ${F28}/src/deadline.c ${F28}/src/eqep.c ${F28}/src/ssi_encoder.c
  ${F28}/src/ssi_spi.c ${F28}/src/pwm.c ${F28}/src/ecan.c ${F28}/src/can_queue.c ${F28}/src/stack_use.c ${F28}/src/hal_f28335.c
  ${F28}/src/board.c
  ${NSNT_ROOT}/hal/can/codec/src/codec.c ${NSNT_ROOT}/hal/can/codec/src/messages.c
  ${NSNT_ROOT}/hal/can/link/src/link.c ${NSNT_ROOT}/hal/can/link/src/operator.c ${NSNT_ROOT}/hal/can/link/src/parameters.c
  robot_config.c ${robot_dir}/nsnt_f28_robot_scenario.c regs_placed.c main_f28335.c codestart.asm)
target_include_directories(nsnt_f28335 PRIVATE ${NSNT_ROOT}/firmware/include ${F28}/include
                           ${NSNT_ROOT}/hal/can/codec/include ${NSNT_ROOT}/hal/can/link/include ${robot_dir})
# code_start (codestart.asm) is where the boot ROM jumps: the entry point of
# the image, and a root the linker's section removal keeps.
target_link_options(nsnt_f28335 PRIVATE ${F28}/F28335.cmd --entry_point=code_start
                    --map_file=${CMAKE_CURRENT_BINARY_DIR}/nsnt_f28335.map)

# Deterministic timing: instructions per control period of the 100 Hz task
# (estimator on, camera at 25 Hz; ports/arm_mps2/bench_main.c), counted under
# QEMU by the plugin of bench/qemu_insn. QEMU's counts are exact and the same
# every run, so a budget is the count measured when it was set plus about 2 %:
# a test fails when a change makes a period costlier than that. Lower the
# budgets when the core gets faster (docs/performance.md says how to measure).
#
#  - timing.plugin_probe: the plugin counts a known instruction stream exactly
#    (plugin_probe.S);
#  - timing.build_images: builds the bench images for both targets (a fixture
#    of the tests below);
#  - timing.<target>_n<N>: mean and max instructions per period within the
#    budget, and as many periods counted as the image ran.
# All are skipped, with the reason, without arm-none-eabi-gcc or qemu-system-arm.
if(TARGET nsnt_insn_count)
  set(plugin $<TARGET_FILE:nsnt_insn_count>)
else()
  set(plugin ${CMAKE_BINARY_DIR}/bench/qemu_insn/no-plugin-without-qemu.so) # the scripts say so and skip
endif()
set(images ${CMAKE_BINARY_DIR}/timing)

add_test(NAME timing.plugin_probe
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_plugin_probe.sh ${plugin}
                 ${CMAKE_CURRENT_SOURCE_DIR}/plugin_probe.S ${PROJECT_SOURCE_DIR}/ports/arm_mps2/mps2.ld
                 ${CMAKE_CURRENT_BINARY_DIR}/probe)
set_tests_properties(timing.plugin_probe PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60 LABELS timing
                     PASS_REGULAR_EXPRESSION "plugin probe: PASS")

if(NOT TARGET nsnt-config-gen)
  return() # the bench images need EA's configuration, generated on the host
endif()
add_test(NAME timing.build_images
         COMMAND bash ${PROJECT_SOURCE_DIR}/ports/arm_mps2/build.sh ${PROJECT_SOURCE_DIR} ${images}
                 $<TARGET_FILE:nsnt-config-gen> cortex-m4f cortex-m3)
set_tests_properties(timing.build_images PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS timing
                     FIXTURES_SETUP nsnt_timing_images)

# nsnt_timing_test(<target> <core> <N> <max mean> <max max>): the budget of one image.
function(nsnt_timing_test target core n max_mean max_max)
  string(REPLACE "-" "_" name ${target})
  add_test(NAME timing.${name}_${core}_n${n}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_timing.sh ${PROJECT_SOURCE_DIR} ${plugin}
                   ${images}/${target}/nsnt_bench_${core}_n${n}.elf ${max_mean} ${max_max})
  set_tests_properties(timing.${name}_${core}_n${n} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS timing
                       FIXTURES_REQUIRED nsnt_timing_images)
endfunction()

# Budgets: instructions per period, mean and max over 3000 periods, of the
# Cortex-M4F on the float core, and of the Cortex-M3 (no FPU) on the
# fixed-point core and on the float core in software float. Measured on this
# tree (mean / max), budget = measured x 1.02:
#   target      core   N    mean       max
#   cortex-m4f  float  1    1418.3      2552
#   cortex-m4f  float  3    1699.5      2790
#   cortex-m4f  float 10    2686.3      3625
#   cortex-m4f  float 20    4090.7      4815
#   cortex-m3   fixed  1    5496.3      6824
#   cortex-m3   fixed  3    6906.9      8525
#   cortex-m3   fixed 10   12710.0     13598
#   cortex-m3   fixed 20   19940.8     21541
#   cortex-m3   float  1   15236.7     17469
#   cortex-m3   float  3   19219.1     21627
#   cortex-m3   float 10   33335.0     35904
#   cortex-m3   float 20   51929.8     55227
nsnt_timing_test(cortex-m4f float 1 1447 2604)
nsnt_timing_test(cortex-m4f float 3 1734 2846)
nsnt_timing_test(cortex-m4f float 10 2741 3698)
nsnt_timing_test(cortex-m4f float 20 4173 4912)
nsnt_timing_test(cortex-m3 fixed 1 5607 6961)
nsnt_timing_test(cortex-m3 fixed 3 7046 8696)
nsnt_timing_test(cortex-m3 fixed 10 12965 13870)
nsnt_timing_test(cortex-m3 fixed 20 20340 21972)
nsnt_timing_test(cortex-m3 float 1 15542 17819)
nsnt_timing_test(cortex-m3 float 3 19604 22060)
nsnt_timing_test(cortex-m3 float 10 34002 36623)
nsnt_timing_test(cortex-m3 float 20 52969 56332)

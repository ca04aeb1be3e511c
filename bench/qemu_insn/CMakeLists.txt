# The QEMU instruction-count plugin (insn_count_plugin.c), a host shared
# library loaded by qemu-system-arm -plugin; built when QEMU is installed.
# insn_bench.py runs the port's bench images with it (docs/performance.md).
find_program(NSNT_QEMU_SYSTEM_ARM qemu-system-arm)
if(NOT NSNT_QEMU_SYSTEM_ARM)
  message(STATUS "nsnt: no qemu-system-arm: the instruction-count plugin and its benchmark are left out")
  return()
endif()
add_library(nsnt_insn_count MODULE insn_count_plugin.c)
# qemu-system-arm, which loads it, is not instrumented: the plugin is built
# without the sanitizer options of an instrumented tree (cmake/NsntSanitize.cmake),
# whose runtime would have to come first in the process.
set_target_properties(nsnt_insn_count PROPERTIES COMPILE_OPTIONS "" LINK_OPTIONS "")
set_target_properties(nsnt_insn_count PROPERTIES C_STANDARD 11 C_VISIBILITY_PRESET hidden)
target_compile_options(nsnt_insn_count PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Werror)

# nsnt-bench-insn (not built by default, not a test): builds the bench images
# of ports/arm_mps2 for the Cortex-M4F and the Cortex-M3, float and fixed-point
# core, and prints the instructions per period of each with the breakdown
# per module and function.
#   cmake --build build --target nsnt-bench-insn
if(NSNT_BUILD_HOST_SIM)
  set(config_gen $<TARGET_FILE:nsnt-config-gen>)
else()
  set(config_gen ${NSNT_CONFIG_GEN})
endif()
set(bench_dir ${CMAKE_BINARY_DIR}/bench-insn)
set(bench_images)
foreach(target cortex-m4f cortex-m3)
  foreach(core float fixed)
    foreach(n 1 3 10 20)
      list(APPEND bench_images ${bench_dir}/${target}/nsnt_bench_${core}_n${n}.elf)
    endforeach()
  endforeach()
endforeach()
add_custom_target(nsnt-bench-insn
  COMMAND bash ${PROJECT_SOURCE_DIR}/ports/arm_mps2/build.sh ${PROJECT_SOURCE_DIR} ${bench_dir} ${config_gen}
          cortex-m4f cortex-m3
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/insn_bench.py --plugin $<TARGET_FILE:nsnt_insn_count> ${bench_images}
  DEPENDS nsnt_insn_count
  USES_TERMINAL
  VERBATIM)
if(NSNT_BUILD_HOST_SIM)
  add_dependencies(nsnt-bench-insn nsnt-config-gen)
endif()

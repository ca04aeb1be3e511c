# Benchmarks: programs that print figures. Not tests; ctest does not run them.
add_executable(nsnt-bench-step step_bench.c)
target_link_libraries(nsnt-bench-step PRIVATE nsnt_core nsnt_ea_config)

# Instructions per control period under QEMU: the plugin, and
# nsnt-bench-insn, which builds the port's bench images (ports/arm_mps2) for
# the Cortex-M4F and the Cortex-M3 and prints their counts with the
# breakdown per module (docs/performance.md).
add_subdirectory(qemu_insn)

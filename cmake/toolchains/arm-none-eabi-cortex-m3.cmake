# Toolchain: GCC for bare-metal ARM (Debian gcc-arm-none-eabi), Cortex-M3: no
# FPU, so every float operation is a libgcc software routine (__aeabi_fadd,
# ...). The port (ports/arm_mps2) runs under QEMU's mps2-an385 board; its
# instruction counts show the cost of the float core on a core without an
# FPU, next to the fixed-point core.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(NSNT_ARM_CPU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
# -fno-math-errno as on the M4F: the core reads no errno.
set(CMAKE_C_FLAGS_INIT "${NSNT_ARM_CPU_FLAGS} -ffreestanding -fno-math-errno -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${NSNT_ARM_CPU_FLAGS} -nostdlib -nostartfiles -Wl,--gc-sections")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# The target's name in reports and the QEMU board that runs it.
set(NSNT_ARM_TARGET "Cortex-M3, software float")
set(NSNT_QEMU_MACHINE mps2-an385)

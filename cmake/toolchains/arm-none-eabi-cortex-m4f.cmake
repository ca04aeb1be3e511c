# Toolchain: GCC for bare-metal ARM (Debian gcc-arm-none-eabi), Cortex-M4F with
# hardware single-precision float. Used to prove that firmware/ needs nothing
# from a hosted C library: the port (ports/arm_mps2) links with -nostdlib and
# libm only, and runs under QEMU's mps2-an386 board.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(NSNT_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
# -fno-math-errno: the core reads no errno, so __builtin_sqrtf is vsqrt.f32
# alone, with no call kept for a negative argument.
set(CMAKE_C_FLAGS_INIT "${NSNT_ARM_CPU_FLAGS} -ffreestanding -fno-math-errno -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${NSNT_ARM_CPU_FLAGS} -nostdlib -nostartfiles -Wl,--gc-sections")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# The target's name in reports and the QEMU board that runs it.
set(NSNT_ARM_TARGET "Cortex-M4F, hardware single-precision float")
set(NSNT_QEMU_MACHINE mps2-an386)

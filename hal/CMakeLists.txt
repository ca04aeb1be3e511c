# The backends of the core's HAL interface (firmware/include/nsnt/hal.h).
# Each depends on the core, never the reverse: the core defines the seam,
# and an executable links exactly one backend beside nsnt_task.

# The host backend the SIL links; its setters play the world.
add_library(nsnt_hal_host STATIC host/hal_host.c)
target_include_directories(nsnt_hal_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/host/include)
target_link_libraries(nsnt_hal_host PUBLIC nsnt_core)
nsnt_firmware_warnings(nsnt_hal_host)

# The TMS320F28335 backend, its drivers built on the host for the tests
# (the target image: hal/f28335/target, with TI's cl2000).
add_subdirectory(f28335)

# The CAN message set's codec, shared by the target and the host (hal/can/nsnt.dbc).
add_subdirectory(can/codec)
# The DSP side of the link over that codec (camera pairing, commands, telemetry).
add_subdirectory(can/link)

# The host backend's end of the CAN link (the SIL on the simulated bus).
add_library(nsnt_hal_host_can STATIC host/hal_host_can.c)
target_link_libraries(nsnt_hal_host_can PUBLIC nsnt_hal_host nsnt_can_link nsnt_task)
nsnt_firmware_warnings(nsnt_hal_host_can)

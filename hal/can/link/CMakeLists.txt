# The DSP side of the CAN link: camera pairing, operator commands and
# parameter writes, the PC heartbeat, telemetry frames. Portable C99 for the
# C28x and the host (the F28335 backend and the SIL call it). The operator
# state machine (src/operator.c) drives the control task (nsnt_task).
add_library(nsnt_can_link STATIC src/link.c src/operator.c src/parameters.c)
target_include_directories(nsnt_can_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nsnt_can_link PUBLIC nsnt_can_codec nsnt_task nsnt_core)
nsnt_firmware_warnings(nsnt_can_link)

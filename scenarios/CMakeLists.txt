# The firmware configuration of EA (Table I), generated from EA.yaml at build
# time (cmake/NsntConfigGen.cmake), for the programs that run EA on the core
# alone: the step bench and the task's unit test. The Cortex-M images
# generate the same file in their own cross build (ports/arm_mps2).
nsnt_generate_config(ea_dir ${CMAKE_CURRENT_SOURCE_DIR}/EA.yaml nsnt_ea)
add_library(nsnt_ea_config STATIC ${ea_dir}/nsnt_ea_scenario.c)
target_include_directories(nsnt_ea_config PUBLIC ${ea_dir})
target_link_libraries(nsnt_ea_config PUBLIC nsnt_core)
nsnt_firmware_warnings(nsnt_ea_config)

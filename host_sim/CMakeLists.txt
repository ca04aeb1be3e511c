# nsnt-sim: the software-in-the-loop simulator. The library nsnt_sim holds
# everything (scenario parser, plant, runner, writers) so that tests link it;
# the executable is a thin main().
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)        # the command lines (cli.cpp, config_gen.cpp, trace_columns_main.cpp)
find_package(nlohmann_json REQUIRED) # summary.json (summary.cpp), nsnt-trace-columns --json

add_library(nsnt_sim STATIC
  # the scenario and its parser (docs/scenarios.md)
  src/numbers.cpp
  src/yaml_reader.cpp
  src/overrides.cpp
  src/scenario.cpp
  src/scenario_parser.cpp
  src/scenario_realistic_parser.cpp
  # model/: the simulated vehicle
  src/chain.cpp
  src/plant.cpp
  src/motor.cpp
  src/wheel_drive.cpp
  src/driven_plant.cpp
  # sensors/: what the realistic mode measures of it (docs/realistic_mode.md)
  src/rng.cpp
  src/encoders.cpp
  src/camera.cpp
  src/can_bus.cpp
  src/can_pc_node.cpp
  src/sensors.cpp
  # run/: the two closed loops, their metrics and pacing
  src/run.cpp
  src/ideal_runner.cpp
  src/realistic_runner.cpp
  src/metrics.cpp
  src/pacer.cpp
  # the task's endpoint: in this process, or on the emulated MCU (docs/pil.md)
  src/task_endpoint.cpp
  src/pil_link.cpp
  ${PROJECT_SOURCE_DIR}/ports/arm_mps2/pil_wire.c
  # io/: command line and outputs
  src/cli.cpp
  src/command_line.cpp
  src/config_gen.cpp
  src/trace_writer.cpp
  src/summary.cpp)
target_include_directories(nsnt_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                            ${PROJECT_SOURCE_DIR}/ports/arm_mps2) # pil_wire.h
target_link_libraries(nsnt_sim PUBLIC nsnt_task nsnt_hal_host nsnt_hal_host_can Eigen3::Eigen
                               PRIVATE yaml-cpp CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(nsnt_sim PRIVATE NSNT_SIM_VERSION="${PROJECT_VERSION}")
nsnt_host_warnings(nsnt_sim)

# LCM output (--lcm, --lcm-log; docs/lcm.md): the real publisher when
# cmake/NsntLcm.cmake found LCM, else a stub whose open() says why not.
target_sources(nsnt_sim PRIVATE src/lcm_options.cpp)
if(NSNT_LCM_FOUND)
  target_sources(nsnt_sim PRIVATE src/lcm_publisher.cpp)
  target_link_libraries(nsnt_sim PRIVATE nsnt_lcmtypes_cpp)
else()
  target_sources(nsnt_sim PRIVATE src/lcm_publisher_none.cpp)
  set_source_files_properties(src/lcm_publisher_none.cpp PROPERTIES
    COMPILE_DEFINITIONS "NSNT_LCM_SKIP_REASON=\"${NSNT_LCM_SKIP_REASON}\"")
endif()

add_executable(nsnt-sim src/main.cpp)
target_link_libraries(nsnt-sim PRIVATE nsnt_sim)
nsnt_host_warnings(nsnt-sim)

# nsnt-config-gen: a scenario as the firmware images' C configuration
# (cmake/NsntConfigGen.cmake runs it at build time; docs/flashing.md).
add_executable(nsnt-config-gen src/config_gen_main.cpp)
target_link_libraries(nsnt-config-gen PRIVATE nsnt_sim)
nsnt_host_warnings(nsnt-config-gen)

# nsnt-trace-columns: the per-period record (nsnt/sim/run/record.hpp) as JSON for
# the Python tools and as the Markdown table of docs/trace_columns.md.
add_executable(nsnt-trace-columns src/trace_columns_main.cpp)
target_include_directories(nsnt-trace-columns PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src) # command_line.hpp
target_link_libraries(nsnt-trace-columns PRIVATE nsnt_sim CLI11::CLI11 nlohmann_json::nlohmann_json)
nsnt_host_warnings(nsnt-trace-columns)

# Tests of the host simulator: GoogleTest binaries linking nsnt_sim, and
# command-line tests that run the nsnt-sim executable.
function(nsnt_sim_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE nsnt_sim GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
  target_compile_definitions(${name} PRIVATE
    NSNT_SCENARIO_DIR="${NSNT_SOURCE_DIR}/scenarios"
    NSNT_BAD_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenarios")
  nsnt_host_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS host_sim)
endfunction()

# Imported targets are visible only where they were found: the tests that read
# summary.json back or drive the CLI11 app find them here too.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

nsnt_sim_test(plant_test plant_test.cpp)
nsnt_sim_test(scenario_test scenario_test.cpp)
nsnt_sim_test(writers_test writers_test.cpp)
nsnt_sim_test(summary_json_test summary_json_test.cpp)
target_link_libraries(summary_json_test PRIVATE nlohmann_json::nlohmann_json) # reads summary.json back
# The command line's internals (numbers.hpp, lcm_options.hpp) and cli_main.
nsnt_sim_test(cli_options_test cli_options_test.cpp)
target_include_directories(cli_options_test PRIVATE ${NSNT_SOURCE_DIR}/host_sim/src)
target_link_libraries(cli_options_test PRIVATE CLI11::CLI11)
# --set on the scenario tree, its error attribution, and SHA-256 (host_sim/src/overrides.hpp).
nsnt_sim_test(overrides_test overrides_test.cpp)
target_include_directories(overrides_test PRIVATE ${NSNT_SOURCE_DIR}/host_sim/src)
# The trace's %.9g number formatter against std::to_chars (host_sim/src/number_format.hpp).
nsnt_sim_test(number_format_test number_format_test.cpp)
target_include_directories(number_format_test PRIVATE ${NSNT_SOURCE_DIR}/host_sim/src)
# The per-period record as trace.csv gets it (nsnt/sim/run/record.hpp).
nsnt_sim_test(record_test record_test.cpp)
# The realistic mode: its models, and its closed loop (docs/realistic_mode.md).
nsnt_sim_test(realistic_models_test realistic_models_test.cpp)
nsnt_sim_test(realistic_loop_test realistic_loop_test.cpp)
# The fixed-point core in closed loop against the float core (docs/fixed-point.md).
nsnt_sim_test(fixed_core_test fixed_core_test.cpp)
# The joint limit in closed loop: a jackknifing run stopped at the limit.
nsnt_sim_test(joint_limit_test joint_limit_test.cpp)
# The simulated CAN bus and the SIL over it (docs/can.md, "The SIL on the bus").
nsnt_sim_test(can_bus_test can_bus_test.cpp)
nsnt_sim_test(can_loop_test can_loop_test.cpp)
# Parameters at the edges of their plausible ranges: accepted, and every run finite or
# ended by the divergence verdict (host_sim/src/scenario_ranges.hpp, run_book.hpp).
nsnt_sim_test(extreme_test extreme_test.cpp)
target_include_directories(extreme_test PRIVATE ${NSNT_SOURCE_DIR}/host_sim/src)
# nsnt-config-gen, and the EA file it generated at build time (scenarios/).
nsnt_sim_test(config_gen_test config_gen_test.cpp)
target_link_libraries(config_gen_test PRIVATE nsnt_ea_config)

# The faults: of a scenario: each example of scenarios/faults/ detected and stopped.
nsnt_sim_test(fault_scenarios_test fault_scenarios_test.cpp)
target_link_libraries(fault_scenarios_test PRIVATE nlohmann_json::nlohmann_json) # reads summary.json back
# The adversarial fault campaign on the control task and fast loop behind the host HAL.
nsnt_sim_test(fault_campaign_test fault_campaign_test.cpp)

# The paper's experiments EA, EB, EC in ideal mode against the thresholds of Table I.
nsnt_sim_test(closed_loop_test closed_loop_test.cpp)

# nsnt-sim as a user runs it: exit codes, messages, output files.
find_program(NSNT_PYTHON3 python3)
set(cli_script ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh)
set(cli_env "NSNT_SIM=$<TARGET_FILE:nsnt-sim>" "NSNT_SOURCE_DIR=${NSNT_SOURCE_DIR}"
            "NSNT_BAD_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenarios"
            "NSNT_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli" "NSNT_PYTHON3=${NSNT_PYTHON3}")
foreach(case help bad_args option_forms lcm_forms bad_scenarios missing_file directory special_files repeated_options
             end_of_options long_values run_out no_trace trace_every duration_override out_unwritable realistic_out seed_bytes realtime
             set_edits set_refused stdin provenance scenario_hash fail_on)
  add_test(NAME nsnt_sim_cli.${case} COMMAND bash ${cli_script} ${case})
  # 77: a case that cannot check everything (no python3) reports itself skipped.
  set_tests_properties(nsnt_sim_cli.${case} PROPERTIES ENVIRONMENT "${cli_env}" LABELS host_sim
                       SKIP_RETURN_CODE 77)
endforeach()

# The committed copies of the per-period record (the Python tools' column list,
# docs/trace_columns.md) are what nsnt-trace-columns prints from record.hpp.
add_test(NAME host_sim.record_columns_current
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/record_columns_check.sh $<TARGET_FILE:nsnt-trace-columns>
                 "${NSNT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/record_columns")
set_tests_properties(host_sim.record_columns_current PROPERTIES LABELS host_sim)

# nsnt-trace-columns as a user runs it: exit statuses and messages.
add_test(NAME host_sim.trace_columns_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/trace_columns_cli_test.sh $<TARGET_FILE:nsnt-trace-columns>)
set_tests_properties(host_sim.trace_columns_cli PROPERTIES LABELS host_sim)

# The CAN message set (hal/can/nsnt.dbc) and its firmware codec (hal/can/codec):
#  - can.codec_*: round trips and every refusal (GoogleTest, the C codec alone);
#  - can.link_*: the DSP side of the link (hal/can/link) fed with codec frames;
#  - can.operator.*: the operator state machine (hal/can/link) driving a control task;
#  - can.generated_match_dbc: the codec's table, its header and docs/can.md's
#    frame table are what tools/nsnt_can_gen.py makes from the DBC;
#  - can.cantools_cross_check: cantools (an independent DBC implementation)
#    encodes and the C codec decodes, and the reverse, over every signal's range;
#    and cantools decodes the link's telemetry frames and encodes the frames it takes;
#    python-can and cantools read nsnt-sim's --can-log (test_sil_can_log.py).
add_executable(can_codec_test codec_test.cpp)
target_link_libraries(can_codec_test PRIVATE nsnt_can_codec GTest::gtest_main)
nsnt_host_warnings(can_codec_test)
gtest_discover_tests(can_codec_test TEST_PREFIX can.codec. PROPERTIES LABELS can)

add_executable(can_link_test link_test.cpp)
target_link_libraries(can_link_test PRIVATE nsnt_can_link GTest::gtest_main)
nsnt_host_warnings(can_link_test)
gtest_discover_tests(can_link_test TEST_PREFIX can.link. PROPERTIES LABELS can)

# The operator state machine with a control task behind the host HAL.
add_executable(can_operator_test operator_test.cpp)
target_link_libraries(can_operator_test PRIVATE nsnt_can_link nsnt_hal_host nsnt_ea_config GTest::gtest_main)
nsnt_host_warnings(can_operator_test)
gtest_discover_tests(can_operator_test TEST_PREFIX can.operator. PROPERTIES LABELS can)

# The codec over stdin/stdout (JSON lines), for the Python cross-check.
add_executable(nsnt-can-codec-io nsnt_can_codec_io.cpp)
find_package(nlohmann_json REQUIRED)
target_link_libraries(nsnt-can-codec-io PRIVATE nsnt_can_codec nlohmann_json::nlohmann_json)
nsnt_host_warnings(nsnt-can-codec-io)

# The DSP side of the link over stdin/stdout (JSON lines), for the same cross-check.
add_executable(nsnt-can-link-io nsnt_can_link_io.cpp)
target_link_libraries(nsnt-can-link-io PRIVATE nsnt_can_link nlohmann_json::nlohmann_json)
nsnt_host_warnings(nsnt-can-link-io)

if(EXISTS "${NSNT_PYTHON}")
  add_test(NAME can.generated_match_dbc COMMAND "${NSNT_PYTHON}" tools/nsnt_can_gen.py --check
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  # -p no:cacheprovider: leave no .pytest_cache in the source tree.
  add_test(NAME can.cantools_cross_check
           COMMAND "${NSNT_PYTHON}" -m pytest -q -p no:cacheprovider tests/can
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(can.cantools_cross_check PROPERTIES
    ENVIRONMENT "NSNT_CAN_CODEC_IO=$<TARGET_FILE:nsnt-can-codec-io>;NSNT_CAN_LINK_IO=$<TARGET_FILE:nsnt-can-link-io>;NSNT_SIM=$<$<TARGET_EXISTS:nsnt-sim>:$<TARGET_FILE:nsnt-sim>>")
else()
  foreach(t can.generated_match_dbc can.cantools_cross_check)
    add_test(NAME ${t}
             COMMAND sh -c "echo 'SKIPPED: project venv not found at ${NSNT_PYTHON}; run scripts/nsnt.sh setup'; exit 77")
  endforeach()
endif()
set_tests_properties(can.generated_match_dbc can.cantools_cross_check PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS can)

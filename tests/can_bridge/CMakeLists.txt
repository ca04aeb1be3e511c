# The PC side of the CAN link, tools/nsnt_can_bridge.py (docs/can.md):
#  - can_bridge.timesync: the DSP clock fit on synthetic heartbeats;
#  - can_bridge.counters: the counter rule on reception (window, replay, re-sync);
#  - can_bridge.slcan_pty: the operator commands as a separate process over
#    slcan on a pty, against a peer speaking the slcan text itself;
#  - can_bridge.lcm_memq: LCM (memq://) <-> the bridge <-> a virtual CAN bus;
#  - can_bridge.socketcan_vcan: the same over SocketCAN on vcan0; skipped (77)
#    with the reason where the kernel has no vcan.
set(bridge_tests can_bridge.timesync can_bridge.counters can_bridge.slcan_pty can_bridge.lcm_memq can_bridge.socketcan_vcan)
if(EXISTS "${NSNT_PYTHON}")
  # -p no:cacheprovider: leave no .pytest_cache in the source tree.
  set(pytest "${NSNT_PYTHON}" -m pytest -q -p no:cacheprovider)
  add_test(NAME can_bridge.timesync COMMAND ${pytest} tests/can_bridge/test_timesync.py
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  add_test(NAME can_bridge.counters COMMAND ${pytest} tests/can_bridge/test_counters.py
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  add_test(NAME can_bridge.slcan_pty COMMAND ${pytest} tests/can_bridge/test_slcan_pty.py
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  if(NSNT_LCM_FOUND)
    add_test(NAME can_bridge.lcm_memq COMMAND ${pytest} tests/can_bridge/test_bridge_lcm.py
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(can_bridge.lcm_memq PROPERTIES
      ENVIRONMENT "NSNT_LCMTYPES_PYTHON_DIR=${NSNT_LCMTYPES_PYTHON_DIR}")
  else()
    add_test(NAME can_bridge.lcm_memq
             COMMAND sh -c "echo 'SKIPPED: no LCM: ${NSNT_LCM_SKIP_REASON}'; exit 77")
  endif()
  add_test(NAME can_bridge.socketcan_vcan
           COMMAND "${NSNT_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/socketcan_vcan_check.py")
else()
  foreach(t ${bridge_tests})
    add_test(NAME ${t}
             COMMAND sh -c "echo 'SKIPPED: project venv not found at ${NSNT_PYTHON}; run scripts/nsnt.sh setup'; exit 77")
  endforeach()
endif()
set_tests_properties(${bridge_tests} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS can_bridge)

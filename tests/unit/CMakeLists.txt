# Unit tests of the firmware core: one binary per module, each linking only
# the core (and, for the task, the host HAL backend it names).
function(nsnt_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE nsnt_core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
  nsnt_host_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)
endfunction()

nsnt_unit_test(kinematics_test kinematics_test.cpp)
nsnt_unit_test(cascade_test cascade_test.cpp)
nsnt_unit_test(outer_loop_test outer_loop_test.cpp)
nsnt_unit_test(velocity_scaling_test velocity_scaling_test.cpp)
nsnt_unit_test(reference_test reference_test.cpp)
nsnt_unit_test(vehicle_test vehicle_test.cpp)
nsnt_unit_test(steady_state_test steady_state_test.cpp)
nsnt_unit_test(mathf_test mathf_test.cpp)
nsnt_unit_test(trig_test trig_test.cpp)
nsnt_unit_test(status_test status_test.cpp)

# The task test links the host HAL backend, the fake it drives, and EA's
# configuration generated from scenarios/EA.yaml.
if(NSNT_HAVE_CONFIG_GEN)
  nsnt_unit_test(control_task_test control_task_test.cpp)
  target_link_libraries(control_task_test PRIVATE nsnt_task nsnt_hal_host nsnt_ea_config)
  nsnt_unit_test(control_task_start_test control_task_start_test.cpp)
  target_link_libraries(control_task_start_test PRIVATE nsnt_task nsnt_hal_host nsnt_ea_config)
endif()
nsnt_unit_test(pose_estimator_test pose_estimator_test.cpp)
nsnt_unit_test(wheel_pi_test wheel_pi_test.cpp)
nsnt_unit_test(fast_loop_test fast_loop_test.cpp)
target_compile_definitions(fast_loop_test PRIVATE NSNT_ARCHITECTURE_MD="${NSNT_SOURCE_DIR}/docs/architecture.md")
# The fault policy on the host backend, with the task that raises the core's faults.
nsnt_unit_test(fault_policy_host_test fault_policy_host_test.cpp)
target_link_libraries(fault_policy_host_test PRIVATE nsnt_task nsnt_hal_host)

# The fixed-point twin: its arithmetic, and every kernel against double
# precision beside the float core (one test body, a bound per format).
nsnt_unit_test(qmath_q_test qmath_q_test.cpp)
nsnt_unit_test(kernels_q_test kernels_q_test.cpp)

# The core built without the float core (an integer-only part): its own copy
# of the firmware sources and the host backend, with NSNT_WITH_FLOAT_CORE=0.
get_target_property(nsnt_core_sources nsnt_core SOURCES)
list(TRANSFORM nsnt_core_sources PREPEND ${NSNT_SOURCE_DIR}/firmware/)
add_executable(fixed_only_build_test fixed_only_build_test.cpp ${nsnt_core_sources}
  ${NSNT_SOURCE_DIR}/firmware/src/control_task.c ${NSNT_SOURCE_DIR}/hal/host/hal_host.c)
target_compile_definitions(fixed_only_build_test PRIVATE NSNT_WITH_FLOAT_CORE=0)
target_include_directories(fixed_only_build_test PRIVATE ${NSNT_SOURCE_DIR}/firmware/include
  ${NSNT_SOURCE_DIR}/hal/host/include)
target_link_libraries(fixed_only_build_test PRIVATE GTest::gtest_main m)
nsnt_host_warnings(fixed_only_build_test)
gtest_discover_tests(fixed_only_build_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)

# The portable control core: C99, float and its fixed-point twin, static storage, no I/O.
# nsnt_core holds the pure modules and declares the HAL interface
# (include/nsnt/hal.h); nsnt_task is the 100 Hz task, the one caller of that
# interface, and needs one HAL backend (hal/) at link time.
add_library(nsnt_core STATIC
  src/status.c
  src/mathf.c
  src/trig.c
  src/vehicle.c
  src/kinematics.c
  src/cascade.c
  src/outer_loop.c
  src/velocity_scaling.c
  src/reference.c
  src/controller.c
  src/wheel_pi.c
  src/fast_loop.c
  src/pose_estimator.c
  # the fixed-point twin (docs/fixed-point.md; headers in include/nsnt/fixed/)
  src/qmath_q.c
  src/kinematics_q.c
  src/cascade_q.c
  src/outer_loop_q.c
  src/velocity_scaling_q.c
  src/reference_q.c
  src/controller_q.c
  src/pose_estimator_q.c
  src/wheel_pi_q.c)
target_include_directories(nsnt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nsnt_core PUBLIC m)
nsnt_firmware_warnings(nsnt_core)
# No errno from libm: sqrt and fabs then compile to the FPU's instructions
# (nsnt/mathf.h), and the core reads no errno anyway.
target_compile_options(nsnt_core PRIVATE -fno-math-errno)

add_library(nsnt_task STATIC src/control_task.c)
target_link_libraries(nsnt_task PUBLIC nsnt_core)
nsnt_firmware_warnings(nsnt_task)
target_compile_options(nsnt_task PRIVATE -fno-math-errno)

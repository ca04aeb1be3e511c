# The processor in the loop (nsnt-sim --pil m4f, docs/pil.md):
#  - pil_wire_test: the protocol's frames and records (host only, no QEMU);
#  - pil_link_test: the host end's failures (timeout, text instead of a
#    frame, a wrong frame, QEMU gone or missing, an image without markers)
#    against stand-ins for QEMU (host only);
#  - pil.ea_agreement: EA for a few seconds in ideal mode on the emulated
#    Cortex-M4F and in this process, compared period by period, and the
#    instructions per period the PIL run reports;
#  - pil.not_a_pil_image: a bench image given as the PIL image ends the run
#    with a message that names the bad frame and shows what the image said.
# The QEMU tests need the images of timing.build_images and skip, saying why,
# without arm-none-eabi-gcc or qemu-system-arm.
add_executable(pil_wire_test pil_wire_test.cpp)
target_link_libraries(pil_wire_test PRIVATE nsnt_sim GTest::gtest_main)
target_include_directories(pil_wire_test PRIVATE ${PROJECT_SOURCE_DIR}/ports/arm_mps2)
nsnt_host_warnings(pil_wire_test)
gtest_discover_tests(pil_wire_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS pil)
add_executable(pil_link_test pil_link_test.cpp)
target_link_libraries(pil_link_test PRIVATE nsnt_sim GTest::gtest_main)
nsnt_host_warnings(pil_link_test)
gtest_discover_tests(pil_link_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS pil)

if(TARGET nsnt_insn_count)
  set(plugin $<TARGET_FILE:nsnt_insn_count>)
else()
  set(plugin ${CMAKE_BINARY_DIR}/bench/qemu_insn/no-plugin-without-qemu.so) # the script says so and skips
endif()
set(images ${CMAKE_BINARY_DIR}/timing/cortex-m4f)
add_test(NAME pil.ea_agreement
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_pil.sh agreement ${PROJECT_SOURCE_DIR} $<TARGET_FILE:nsnt-sim>
                 ${images}/nsnt_pil_m4f.elf ${plugin} ${CMAKE_CURRENT_BINARY_DIR}/ea_agreement)
add_test(NAME pil.not_a_pil_image
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_pil.sh bad_image ${PROJECT_SOURCE_DIR} $<TARGET_FILE:nsnt-sim>
                 ${images}/nsnt_bench_float_n3.elf ${plugin} ${CMAKE_CURRENT_BINARY_DIR}/bad_image)
set_tests_properties(pil.ea_agreement pil.not_a_pil_image PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS pil
                     FIXTURES_REQUIRED nsnt_timing_images)

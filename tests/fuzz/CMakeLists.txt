# libFuzzer targets (NSNT_FUZZ=ON with clang: scripts/nsnt.sh test --fuzz,
# build-fuzz/), each also built with ASan and UBSan (cmake/NsntSanitize.cmake):
#   fuzz.scenario      nsnt::sim::parse_scenario on arbitrary text
#   fuzz.can_decode    nsnt_can_decode, without and with a counter state
#   fuzz.can_link      nsnt_can_link_receive, ticks and pops, telemetry built
#   fuzz.control_task  nsnt_control_task_step on arbitrary sensor values
#   fuzz.pil_wire      the PIL protocol's frame readers and record decoders (nsnt-sim --pil)
# Each ctest runs its target for NSNT_FUZZ_SECONDS from the seed corpus and
# prints libFuzzer's final statistics (executions done, new coverage). New
# inputs go to the build tree's corpus (kept between runs), a crash to
# crashes/<target>/ of the build tree; a crash worth keeping is committed under
# tests/fuzz/crashes/ and replayed by fuzz.crashes.
#
# Seeds: the scenario target reads scenarios/ and the parser tests' refused
# files (tests/host_sim/data/bad_scenarios/) where they are; the binary
# corpora of the others are written by nsnt-fuzz-seeds (make_seeds.cpp) into
# tests/fuzz/corpus/<target>/ (`build-fuzz/tests/fuzz/nsnt-fuzz-seeds tests/fuzz/corpus`).
set(fuzz_targets scenario can_decode can_link control_task pil_wire)
set(NSNT_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz.* ctest runs its target")

# nsnt-fuzz-all: every fuzz program and the seed writer (what the CMake build
# preset "fuzz" builds), so that the list of targets lives only here.
add_custom_target(nsnt-fuzz-all)

if(NSNT_FUZZ_SKIP_REASON)
  foreach(name IN LISTS fuzz_targets)
    add_test(NAME fuzz.${name} COMMAND sh -c "echo 'SKIPPED: ${NSNT_FUZZ_SKIP_REASON}'; exit 77")
    set_tests_properties(fuzz.${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS fuzz)
  endforeach()
  return()
endif()

# nsnt_fuzz_target(<name> <source> <libraries>...): the libFuzzer program nsnt-fuzz-<name>.
function(nsnt_fuzz_target name source)
  add_executable(nsnt-fuzz-${name} ${source})
  target_link_libraries(nsnt-fuzz-${name} PRIVATE ${ARGN})
  target_link_options(nsnt-fuzz-${name} PRIVATE -fsanitize=fuzzer)
  nsnt_host_warnings(nsnt-fuzz-${name})
endfunction()

nsnt_fuzz_target(scenario scenario_fuzz.cpp nsnt_sim)
nsnt_fuzz_target(can_decode can_decode_fuzz.cpp nsnt_can_codec)
nsnt_fuzz_target(can_link can_link_fuzz.cpp nsnt_can_link)
nsnt_fuzz_target(control_task control_task_fuzz.cpp nsnt_task nsnt_hal_host nsnt_ea_config)
nsnt_fuzz_target(pil_wire pil_wire_fuzz.cpp nsnt_sim)
target_include_directories(nsnt-fuzz-pil_wire PRIVATE ${PROJECT_SOURCE_DIR}/ports/arm_mps2)

foreach(name IN LISTS fuzz_targets)
  add_dependencies(nsnt-fuzz-all nsnt-fuzz-${name})
endforeach()

add_executable(nsnt-fuzz-seeds make_seeds.cpp)
target_link_libraries(nsnt-fuzz-seeds PRIVATE nsnt_can_codec nsnt_sim) # nsnt_sim: the PIL protocol
target_include_directories(nsnt-fuzz-seeds PRIVATE ${PROJECT_SOURCE_DIR}/ports/arm_mps2)
nsnt_host_warnings(nsnt-fuzz-seeds)
add_dependencies(nsnt-fuzz-all nsnt-fuzz-seeds)

set(seeds_scenario ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/tests/host_sim/data/bad_scenarios)
foreach(name IN LISTS fuzz_targets)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  set(crashes ${CMAKE_CURRENT_BINARY_DIR}/crashes/${name})
  file(MAKE_DIRECTORY ${work} ${crashes})
  if(DEFINED seeds_${name})
    set(seeds ${seeds_${name}})
  else()
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
  # -max_len: the longest seed (EC.yaml, 4 kB) and room to grow.
  set(options -max_total_time=${NSNT_FUZZ_SECONDS} -max_len=8192 -print_final_stats=1 -artifact_prefix=${crashes}/)
  # An input that runs over 10 s is a hang (tests/fuzz/crashes/scenario/
  # holds the ones yaml-cpp's LoadAll had): libFuzzer stops and the test fails.
  list(APPEND options -timeout=10)
  add_test(NAME fuzz.${name} COMMAND nsnt-fuzz-${name} ${options} ${work} ${seeds})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()

# Every committed reproducer of a fixed bug (tests/fuzz/crashes/<target>/)
# runs once through its target: a fixed bug stays fixed. Open ones wait in
# tests/fuzz/crashes/open/<target>/ (not run).
file(GLOB crash_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/crashes/*)
foreach(dir IN LISTS crash_dirs)
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND TARGET nsnt-fuzz-${name} AND NOT name STREQUAL "open")
    file(GLOB inputs ${dir}/*)
    if(inputs)
      add_test(NAME fuzz.crashes.${name} COMMAND nsnt-fuzz-${name} -runs=1 -timeout=5 ${inputs})
      set_tests_properties(fuzz.crashes.${name} PROPERTIES LABELS fuzz)
    endif()
  endif()
endforeach()

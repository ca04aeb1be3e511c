# Instrumented builds of the whole tree (the plain build is neither):
#
#   NSNT_SANITIZE=ON  AddressSanitizer and UndefinedBehaviorSanitizer on every
#                     host target, with -fno-sanitize-recover=all so that a
#                     finding aborts the program and its test fails
#                     (scripts/nsnt.sh test --sanitize, build-sanitize/).
#   NSNT_FUZZ=ON      libFuzzer's coverage instrumentation on every target, as
#                     well as ASan and UBSan, and the fuzz targets of
#                     tests/fuzz/ (clang only; scripts/nsnt.sh test --fuzz,
#                     build-fuzz/).
#
# The options are compile and link options of this project's targets only:
# the cross builds (Cortex-M4F, the F28335 image) have their own toolchain
# files and get none of them.
option(NSNT_SANITIZE "Build every host target with ASan and UBSan (findings abort)" OFF)
option(NSNT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

set(NSNT_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

if(NSNT_SANITIZE OR NSNT_FUZZ)
  add_compile_options(${NSNT_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

# nsnt_sanitizer_exceptions(): called at the end of the top-level
# CMakeLists.txt, once every target exists. GCC 12 with ASan reports the
# members of libstdc++'s std::function inside <regex> as maybe uninitialised
# in tests/f28335/regs_layout_test.cpp, the one source that uses <regex>: the
# instrumentation misleads the warning's flow analysis. Only that source of
# the sanitizer build drops the warning; the plain build keeps it as an error.
function(nsnt_sanitizer_exceptions)
  if(NSNT_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND TARGET nsnt_f28_regs_layout_test)
    set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/f28335/regs_layout_test.cpp
                                DIRECTORY ${PROJECT_SOURCE_DIR}/tests/f28335
                                PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
  endif()
endfunction()

# NSNT_FUZZ_SKIP_REASON: empty when the fuzz targets can be built, else why not.
set(NSNT_FUZZ_SKIP_REASON "")
if(NSNT_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    string(CONCAT NSNT_FUZZ_SKIP_REASON
           "libFuzzer needs clang, this build uses ${CMAKE_C_COMPILER_ID} ${CMAKE_C_COMPILER_VERSION} "
           "(install clang-16 and libclang-rt-16-dev: scripts/nsnt.sh setup)")
  else()
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

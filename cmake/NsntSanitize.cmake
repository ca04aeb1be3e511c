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
# CMakeLists.txt, once every directory is known. GCC 12 with ASan reports the
# members of libstdc++'s std::function inside <regex> as maybe uninitialised:
# the instrumentation misleads the warning's flow analysis. Only the test
# sources that include <regex> drop the warning, and only in the sanitizer
# build; the plain build keeps it as an error.
function(nsnt_sanitizer_exceptions)
  if(NOT NSNT_SANITIZE OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR NOT NSNT_BUILD_TESTS)
    return()
  endif()
  file(GLOB_RECURSE sources ${PROJECT_SOURCE_DIR}/tests/*.cpp)
  foreach(source IN LISTS sources)
    file(STRINGS ${source} regex_include REGEX "^#include <regex>")
    if(regex_include)
      get_filename_component(dir ${source} DIRECTORY)
      set_source_files_properties(${source} DIRECTORY ${dir} PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
    endif()
  endforeach()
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

# Fails when the linked image holds software double-precision routines
# (__aeabi_d*, __adddf3, __muldf3, ...): a double crept into the build.
execute_process(COMMAND ${NM} --defined-only ${ELF} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${ELF}")
endif()
string(REGEX MATCHALL "[^\n]* (__aeabi_d[a-z0-9]+|__[a-z]+df[0-9]|__[a-z]+df)[^\n]*" hits "${symbols}")
if(hits)
  string(REPLACE ";" "\n  " hits "${hits}")
  message(FATAL_ERROR "double-precision routines in ${ELF}:\n  ${hits}")
endif()
message(STATUS "no double-precision routines in ${ELF}")

# The nsnt Python package (docs/python.md): python/nsnt/__init__.py and the
# extension module _nsnt (pybind11) built from nsnt_sim, both placed in
# ${CMAKE_CURRENT_BINARY_DIR}/nsnt, the directory scripts/nsnt.sh puts on the
# venv's path (a .pth file). Without pybind11 or Python's headers the package
# is left out, and NSNT_PYTHON_MODULE_SKIP_REASON says why (tests/python/ skips).

# pybind11's FindPythonLibsNew: the interpreter the module is for, the project venv's.
if(EXISTS "${NSNT_PYTHON}")
  set(PYTHON_EXECUTABLE "${NSNT_PYTHON}")
endif()
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  set(NSNT_PYTHON_MODULE_SKIP_REASON "pybind11 not found (Debian: apt-get install pybind11-dev)" PARENT_SCOPE)
  message(STATUS "nsnt: no Python module: pybind11 not found (Debian: apt-get install pybind11-dev)")
  return()
endif()

# A shared module links the static nsnt_sim and what it links: all position-independent.
function(nsnt_position_independent target)
  get_target_property(imported ${target} IMPORTED)
  get_target_property(type ${target} TYPE)
  if(imported OR NOT type STREQUAL "STATIC_LIBRARY")
    return()
  endif()
  get_target_property(done ${target} POSITION_INDEPENDENT_CODE)
  if(done)
    return()
  endif()
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  get_target_property(links ${target} LINK_LIBRARIES)
  if(links)
    foreach(link IN LISTS links)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
      if(TARGET ${link})
        nsnt_position_independent(${link})
      endif()
    endforeach()
  endif()
endfunction()
nsnt_position_independent(nsnt_sim)

pybind11_add_module(nsnt_python_module MODULE nsnt_module.cpp)
set_target_properties(nsnt_python_module PROPERTIES
  OUTPUT_NAME _nsnt
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/nsnt)
target_include_directories(nsnt_python_module PRIVATE ${PROJECT_SOURCE_DIR}/host_sim/src) # numbers.hpp
target_link_libraries(nsnt_python_module PRIVATE nsnt_sim)
nsnt_host_warnings(nsnt_python_module)

# The pure-Python part beside the module; target nsnt_python builds both.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/nsnt/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/nsnt/__init__.py
          ${CMAKE_CURRENT_BINARY_DIR}/nsnt/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nsnt/__init__.py
  VERBATIM)
add_custom_target(nsnt_python ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/nsnt/__init__.py nsnt_python_module)
set(NSNT_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)

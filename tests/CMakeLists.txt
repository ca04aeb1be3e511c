# The ctest suite. Each folder registers its own tests:
#   unit/      firmware core, one GoogleTest binary per module
#   host_sim/  plant, scenario parser, nsnt-sim command, closed-loop runs
#   tools/     the Python plotting tool (needs the project venv)
#   lcm/       LCM message types, nsnt-sim's LCM log and udpm streams (docs/lcm.md)
#   cross/     portability check and the freestanding Cortex-M4F and Cortex-M3 self-tests
#   timing/    instructions per control period under QEMU, within budgets
#   can/       the CAN message set's codec, cross-checked with cantools (needs the venv)
#   can_bridge/ the PC side of the CAN link, tools/nsnt_can_bridge.py (needs the venv)
#   python/    the nsnt Python package against nsnt-sim (needs the venv and the module)
#   pil/       the control task on the emulated Cortex-M4F in the loop (nsnt-sim --pil m4f)
find_package(GTest REQUIRED)
include(GoogleTest)

# Where the scenario files and test data live, for tests that read them.
set(NSNT_SOURCE_DIR ${PROJECT_SOURCE_DIR})

add_subdirectory(unit)
add_subdirectory(cross)
add_subdirectory(timing)
if(TARGET nsnt_f28_hal)
  add_subdirectory(f28335)  # F28335 drivers on RAM register blocks
endif()
if(NSNT_BUILD_HOST_SIM)
  add_subdirectory(host_sim)
  add_subdirectory(tools)  # runs nsnt-sim
  add_subdirectory(can)    # after tools/: uses its NSNT_PYTHON
  add_subdirectory(can_bridge)
  add_subdirectory(python) # the nsnt Python package (python/)
  add_subdirectory(pil)    # nsnt-sim --pil m4f
endif()
add_subdirectory(lcm)  # registers its tests as skipped, with the reason, without LCM or nsnt-sim

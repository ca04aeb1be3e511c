# python.api: the nsnt Python package (python/, docs/python.md) against
# nsnt-sim: summary and trace of EA (ideal and realistic, seed 1) value for
# value and trace.csv byte for byte, the options and overrides (against --set),
# and nsnt-sim's messages for bad input (test_nsnt_api.py). Run with the project venv's python and the
# build's package on PYTHONPATH; skipped, with the reason, without either.
if(NOT EXISTS "${NSNT_PYTHON}")
  set(skip_reason "project venv not found at ${NSNT_PYTHON}; run scripts/nsnt.sh setup")
elseif(NOT NSNT_PYTHON_MODULE_DIR)
  set(skip_reason "the nsnt Python module was not built: ${NSNT_PYTHON_MODULE_SKIP_REASON}")
endif()
if(skip_reason)
  add_test(NAME python.api COMMAND sh -c "echo 'SKIPPED: ${skip_reason}'; exit 77")
else()
  # -p no:cacheprovider: leave no .pytest_cache in the source tree.
  add_test(NAME python.api
           COMMAND "${NSNT_PYTHON}" -m pytest -q -p no:cacheprovider tests/python
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(python.api PROPERTIES
    ENVIRONMENT "PYTHONPATH=${NSNT_PYTHON_MODULE_DIR};NSNT_SIM=$<TARGET_FILE:nsnt-sim>")
endif()
set_tests_properties(python.api PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS python)

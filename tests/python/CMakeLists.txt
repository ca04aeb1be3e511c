# python.api: the nsnt Python package (python/, docs/python.md) against
# nsnt-sim: summary and trace of EA (ideal and realistic, seed 1) value for
# value and trace.csv byte for byte, the options and overrides (against --set),
# and nsnt-sim's messages for bad input (test_nsnt_api.py). Run with the project venv's python and the
# build's package on PYTHONPATH; skipped, with the reason, without either.
nsnt_python_package_test(python.api python LABELS python ENVIRONMENT "NSNT_SIM=$<TARGET_FILE:nsnt-sim>")

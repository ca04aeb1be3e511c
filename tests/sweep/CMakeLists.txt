# sweep.dask: nsnt-sweep (tools/nsnt_sweep.py, docs/sweeps.md) on a Dask
# LocalCluster of two workers: its table against direct nsnt.run calls, a
# resumed run, a run nsnt refuses, bad sweep files, the figures' numbers
# (test_nsnt_sweep.py). Run with the project venv's python and the build's
# package on PYTHONPATH; skipped, with the reason, without either.
nsnt_python_package_test(sweep.dask sweep LABELS sweep python)

"""The experiment harness: config -> dataset -> exact labels -> checks, timed -> table -> report.

``config`` (YAML to typed models), ``datasets`` (seeded cases), ``runner`` (labels, timing,
resume, crashes, provenance), ``results`` (the table, written atomically), ``report`` (metrics
with Wilson intervals, Markdown), ``executors`` (local, processes, dask), ``lock`` (one run per
output folder) and ``cli`` (``graspbench run`` and ``graspbench report``).
"""

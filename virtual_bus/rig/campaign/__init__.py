"""Monte Carlo campaigns of `heavylift sim` runs on Dask distributed (`heavylift campaign`).

    grid.py     the axes (one table entry each), their expansion into runs and each run's key
    run.py      one run on a worker: the sim's own run function, timed, with where it ran
    store.py    the output folder: runs/<key>/summary.json, resume, failures, runs.csv
    execute.py  submitting the runs to a Dask client and collecting them as they finish
    report.py   results.md (success rates, error distributions per group) and the plots

Nothing here imports Dask at module level but execute.py, and only the campaign imports that.
"""

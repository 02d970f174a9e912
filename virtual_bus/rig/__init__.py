"""The simulation rig: the vessel's gateway run against the simulated vessel.

    runner.py      `heavylift sim`: plant host and gateway daemon in lockstep on the timed bus
    cases.py       the friction cases and tasks by name
    report.py      summary.json, the table and the tracking plot of a run
    experiments/   the paper's experiments (`heavylift experiment`)
    faults/        fault campaigns (`heavylift faults`)
    soak/          soaks (`heavylift soak bus|gateway`)
    campaign/      Monte Carlo grids of sim runs on Dask (`heavylift campaign`)

The rig imports the gateway; nothing of the gateway imports the rig.
"""

"""Fault campaigns and soaks: the closed loop under injected faults, judged against rules.

    rules.py     what a fault is and the rules it is held to (Rule, Fault, Context, detector names)
    catalog.py   every fault of the campaigns, with its rule (and why, where a rule was corrected)
    hooks.py     the blocks the campaigns install through the simulation's seams (tampered sensors,
                 a muted drive, frozen frames, a rogue node, ...)
    injector.py  bus fault injection that remembers when it first struck
    campaign.py  runs one fault on its own warmed-up simulation, captures it to MCAP
    monitor.py   per-cycle observation: detectors' first reactions, payload, tracking error
    verdict.py   the verdict on one fault (FaultResult)
    report.py    results.json and results.md
    soak.py      the bus at 100 % load for a long simulated time, checked against the timing model

`heavylift faults` and `heavylift soak bus` are the commands.
"""

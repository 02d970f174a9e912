"""`heavylift experiment`: the paper's experiments (figures 7-11, Table I) and the
friction-robustness study its future work asks for.

One module per experiment (tracking, repeatability, estimator, identification,
robustness); `runs` holds the shared way of running a closed-loop scenario,
`operators` the scripted operators that are not representative tasks, `output`
the results.json / results.md / figure writers. Paper values live in `paper`.
"""

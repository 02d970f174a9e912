"""`heavylift commission friction`: identify the direct drives' friction on the machine and write the
friction file the gateway loads (`[friction] file`, `heavylift sim --friction-file`)."""

from __future__ import annotations

import json
import logging
import math
from pathlib import Path

from heavylift.gateway.cli_args import SEED, Number, OutputFile
from heavylift.gateway.progress import Progress, add_progress
from heavylift.virtual_bus.commands import add_plant_options, add_sea_state, plant_options

log = logging.getLogger("heavylift.commission")

JOINTS = ("J4", "J5", "J6")  # the direct-drive joints, in the machine description's order
EXIT_NOT_COMMISSIONED = 1


def _joint_list(text: str) -> tuple[int, ...]:
    import argparse

    names = tuple(n.strip().upper() for n in text.split(","))
    bad = [n for n in names if n not in JOINTS]
    if not text or bad or len(set(names)) != len(names):
        raise argparse.ArgumentTypeError(f"{text!r}: expected a comma-separated list of {', '.join(JOINTS)}, "
                                         "each once")
    return tuple(sorted(JOINTS.index(n) for n in names))


_joint_list.__name__ = "list"


def register(subparsers) -> None:
    p = subparsers.add_parser("commission", help="commission the machine: identify friction and write a friction "
                                                 "file for the gateway")
    p.add_argument("what", choices=("friction",), help="friction: the direct drives' eq. (2), J4-J6")
    p.add_argument("--out", type=OutputFile("friction file (.toml)"), required=True, metavar="FILE.toml",
                   help="the friction file to write; FILE.json beside it gets the fits, their errors and, "
                        "on a simulated machine, the plant's true parameters")
    p.add_argument("--payload", choices=("heavy", "light"), default="heavy",
                   help="the payload carried while commissioning (the file is that payload's)")
    p.add_argument("--joints", type=_joint_list, default=(0, 1, 2), metavar="J4,J5,J6",
                   help="joints to commission (default all three)")
    p.add_argument("--passes", type=Number("passes", 1, 10, integer=True), default=4,
                   help="identification passes per joint at most; each starts from the last one's fit, and "
                        "they stop once a pass moves a1-a3 by less than 0.5 %% (default 4)")
    p.add_argument("--seed", type=SEED, default=0, help="seeds the simulated machine's noise and sea (default 0)")
    add_sea_state(p)
    add_plant_options(p)
    add_progress(p)
    p.set_defaults(handler=run)


def _sidecar(out: Path) -> Path:
    return out.with_suffix(".json") if out.suffix == ".toml" else out.with_name(out.name + ".json")


def run(args) -> int:
    from heavylift.dbc.machine import load_machine
    from heavylift.gateway.friction_file import DirectFriction, FrictionFile, write_friction_file
    from heavylift.virtual_bus.plant.base_motion import ship_motion
    from heavylift.virtual_bus.rig.commissioning import CommissionSetup, commission_joint, pass_duration

    out = Path(args.out)
    plant_file, variation = plant_options(args)
    setup = CommissionSetup(payload=args.payload, seed=args.seed, joints=args.joints, max_passes=args.passes,
                            base_motion=ship_motion(args.sea_state, args.seed),
                            sim_options={"plant_friction_file": plant_file, "plant_variation": variation})
    drives = [d.name for d in load_machine().drives_of_kind("direct_drive")]
    per_pass = pass_duration(setup)
    results = []
    with Progress(per_pass * setup.max_passes * len(setup.joints), mode=args.progress,
                  desc="heavylift commission") as progress:
        def on_pass(i, n, result):
            errors = (f"model error max {100 * result.max_error:.2f} %, mean {100 * result.mean_error:.2f} %"
                      if result.fit is not None else "")
            errors += "" if result.usable else f" (not usable: {result.reason})"
            log.info("%s pass %d: %s", JOINTS[i], n + 1, errors)

        for k, i in enumerate(setup.joints):
            # the bar counts every pass a joint may take; one that converges early jumps ahead
            base = k * setup.max_passes * per_pass
            results.append(commission_joint(setup, i, on_pass=on_pass,
                                            on_time=lambda n, t, base=base: progress.update(base + n * per_pass + t)))
    report = {"payload": args.payload, "seed": args.seed, "sea_state": args.sea_state,
              "plant_friction_file": None if plant_file is None else plant_file.where,
              "plant_variation": None if variation is None else variation.as_dict(), "joints": {}}
    direct, failed = {}, []
    for r in results:
        name, final = JOINTS[r.joint_index], r.final
        report["joints"][name] = {
            "drive": drives[r.joint_index], "fit": final.fit, "usable": final.usable, "reason": final.reason,
            "n_points": final.n_points, "max_error": final.max_error, "mean_error": final.mean_error,
            "truth": r.truth, "truth_max_error": final.truth_max_error, "truth_mean_error": final.truth_mean_error,
            "fit_vs_truth": (None if final.fit is None or r.truth is None else
                             {k: (final.fit[k] - r.truth[k]) / abs(r.truth[k]) if r.truth[k] else math.nan
                              for k in final.fit}),
            "passes": [p.report() for p in r.passes],
        }
        if not final.usable:
            failed.append(f"{name} ({final.reason})")
        else:
            direct[drives[r.joint_index]] = DirectFriction(**final.fit)
    sidecar = _sidecar(out)
    sidecar.write_text(json.dumps(report, indent=2, allow_nan=True) + "\n")
    if direct:
        write_friction_file(out, FrictionFile({}, direct), header_lines=(
            "heavylift friction file: the direct drives' eq. (2), commissioned by",
            f"heavylift commission friction --payload {args.payload} --seed {args.seed} --sea-state {args.sea_state}",
            f"(fits, their errors and the passes: {sidecar.name})"))
    for name, j in report["joints"].items():
        if j["usable"]:
            f = j["fit"]
            print(f"{name}: a1 {f['a1']:.4g}  a2 {f['a2']:.4g}  a3 {f['a3']:.4g}  a4 {f['a4']:.3g}   model error max "
                  f"{100 * j['max_error']:.2f} %  mean {100 * j['mean_error']:.2f} %  ({len(j['passes'])} passes)")
    if failed:
        print(f"heavylift commission: not commissioned: {', '.join(failed)}; expected a usable fit "
              f"(the file {'has the others' if direct else 'was not written'})")
        return EXIT_NOT_COMMISSIONED
    print(f"friction file {out} (details in {sidecar})")
    return 0

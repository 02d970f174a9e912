"""`heavylift inspect`: what a capture holds, per bus and ID."""

from __future__ import annotations

import argparse

from heavylift.gateway.cli_args import InputFile, seconds


def register(subparsers) -> None:
    p = subparsers.add_parser("inspect", help="summarise a capture: frames per ID, rates, gaps, E2E failures, bus load",
                              description="Summarise FILE.mcap: buses, frames per ID with DBC names, rates, largest "
                                          "gaps, CRC and alive-counter failures, bus load over time, and frames "
                                          "missing from the recording (from the raw frames' sequence numbers, "
                                          "which wrap modulo 2**32).")
    p.add_argument("file", type=InputFile("capture file (.mcap)"), help="capture file (.mcap)")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.add_argument("--window", type=seconds(86_400.0), default=1.0, metavar="S",
                   help="bus load window in seconds (default 1)")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from heavylift.dbc import load_protocol

    from heavylift.gateway.capture.inspect_summary import as_json, as_table, summarise
    from heavylift.gateway.capture.reader import CaptureReader

    # a file that is not a finalised capture raises NotFinalisedError: the command's one error line (cli_args)
    with CaptureReader(args.file) as reader:
        meta = reader.metadata()
        counts = reader.message_counts()
    buses = summarise(args.file, load_protocol(), window_s=args.window)
    if args.json:
        print(as_json(buses))
        return 0
    product = meta.get("heavylift", {})
    print(f"{args.file}: written by heavylift {product.get('version', '?')} at {product.get('created_utc', '?')}, "
          f"DBC {product.get('dbc', '?')} (sha256 {product.get('dbc_sha256', '?')[:12]})")
    if "run" in meta:
        print("run: " + ", ".join(f"{k}={v}" for k, v in meta["run"].items() if k != "json"))
    telemetry = {t: n for t, n in counts.items() if not t.startswith("/can/")}
    if telemetry:
        print("telemetry: " + ", ".join(f"{t} {n}" for t, n in sorted(telemetry.items())))
    print()
    print(as_table(buses, window_s=args.window))
    return 0

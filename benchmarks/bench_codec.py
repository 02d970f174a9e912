"""Codec speed: the generated codecs against cantools, on every message, same run.

    python benchmarks/bench_codec.py

Prints one row per message kind and the geometric-mean ratio. Ratios, not
absolute times, are the figure of merit: the machines are shared and noisy.
"""

from __future__ import annotations

import math
import random
import sys
import timeit
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from heavylift.dbc import load_protocol  # noqa: E402

REPEAT, NUMBER = 5, 2000


def values_for(codec, rng):
    out = {}
    for s in codec.signals:
        if s.is_integer_valued:
            out[s.name] = rng.randint(int(s.minimum), int(s.maximum))
        else:
            lo, hi = round((s.minimum - s.offset) / s.scale), round((s.maximum - s.offset) / s.scale)
            out[s.name] = rng.randint(lo, hi) * s.scale + s.offset
    return out


def best(fn) -> float:
    return min(timeit.repeat(fn, number=NUMBER, repeat=REPEAT)) / NUMBER


def main() -> None:
    proto = load_protocol()
    rng = random.Random(1)
    picked = {}
    for codec in proto.messages:  # one message per layout
        picked.setdefault(codec.layout.split(":", 1)[1].replace(codec.name, ""), codec)
    rows, enc_ratios, dec_ratios = [], [], []
    for codec in picked.values():
        message = proto.db.get_message_by_name(codec.name)
        values = values_for(codec, rng)
        data = codec.encode(values)
        ours_enc = best(lambda: codec.encode(values))
        cantools_enc = best(lambda: message.encode(values))
        cantools_enc_loose = best(lambda: message.encode(values, strict=False))
        ours_dec = best(lambda: codec.decode(data))
        cantools_dec = best(lambda: message.decode(data, decode_choices=False))
        enc_ratios.append(cantools_enc / ours_enc)
        dec_ratios.append(cantools_dec / ours_dec)
        rows.append((codec.name, codec.length, len(codec.signals), ours_enc, cantools_enc, cantools_enc_loose,
                     ours_dec, cantools_dec))
    print(f"{'message':<16} {'B':>3} {'sig':>3} {'enc us':>7} {'cantools':>9} {'(loose)':>8} {'x':>5}"
          f" {'dec us':>7} {'cantools':>9} {'x':>5}")
    for name, n, s, oe, ce, cl, od, cd in rows:
        print(f"{name:<16} {n:>3} {s:>3} {oe * 1e6:>7.2f} {ce * 1e6:>9.2f} {cl * 1e6:>8.2f} {ce / oe:>5.1f}"
              f" {od * 1e6:>7.2f} {cd * 1e6:>9.2f} {cd / od:>5.1f}")
    gm = lambda xs: math.exp(sum(map(math.log, xs)) / len(xs))  # noqa: E731
    print(f"geometric mean speed-up: encode {gm(enc_ratios):.1f}x (vs cantools strict), decode {gm(dec_ratios):.1f}x"
          f"  [target >= 5x both ways]")


if __name__ == "__main__":
    main()

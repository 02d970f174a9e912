"""Progress of a long run on stderr: simulated time, real-time factor, time left.

On a terminal a tqdm bar; in a pipe or CI one plain line every few seconds (no carriage returns, so
logs stay readable); `none` prints nothing. The run feeds it its simulated time (`update(t_sim)`);
wall time is read here only: it is output, never the simulation's time.

tqdm is imported only when a bar is drawn: the daemon's imports stay light.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable
from typing import TextIO

MODES = ("auto", "bar", "lines", "none")
LINE_INTERVAL_S = 5.0  # a line every 5 s wall in a pipe: enough to see it move, few enough for a CI log
BAR_INTERVAL_S = 0.1  # the bar redraws at most 10 times a second: feeding it costs the run nothing
SIMULATED = "s simulated"  # the default unit: the rate is then the real-time factor
BAR_DELAY_S = 1.0  # the bar appears after 1 s: the run's first log lines print whole, before it


def add_progress(parser) -> None:
    parser.add_argument("--progress", choices=MODES, default="auto",
                        help="progress on stderr: a bar on a terminal, a line every few seconds in a pipe "
                             "(auto, the default), always a bar, always lines, or none")


def _duration(s: float) -> str:
    s = max(0, int(round(s)))
    h, rest = divmod(s, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


def _terminal_size(stream) -> tuple[int, int]:
    """The terminal's columns and lines; 80 x 24 where it reports 0 (a fresh pty does, and tqdm draws
    nothing on a 0 x 0 terminal)."""
    try:
        size = os.get_terminal_size(stream.fileno())
    except (AttributeError, OSError, ValueError):
        return 80, 24
    return size.columns or 80, size.lines or 24


class Progress:
    """Progress towards `total` simulated seconds (or `total` runs, faults, ... with another `unit`: a
    command whose pieces' lengths are not known ahead); a context manager (closing prints the last state)."""

    def __init__(self, total: float, *, mode: str = "auto", desc: str = "", unit: str = SIMULATED,
                 stream: TextIO | None = None, line_interval_s: float = LINE_INTERVAL_S,
                 clock: Callable[[], float] = time.monotonic, decimals: int | None = None):
        """decimals: of the amounts shown (default: 1 for simulated seconds, 0 for counts)."""
        if mode not in MODES:
            raise ValueError(f"progress mode {mode!r}; expected one of {', '.join(MODES)}")
        self.stream = sys.stderr if stream is None else stream
        if mode == "auto":
            isatty = getattr(self.stream, "isatty", None)
            mode = "bar" if isatty is not None and isatty() else "lines"
        self.mode, self.total, self.desc, self.unit = mode, float(total), desc, unit
        self.clock, self.line_interval_s = clock, line_interval_s
        self.decimals = (1 if unit == SIMULATED else 0) if decimals is None else decimals
        self.done = 0.0
        self.note = ""  # a short extra, e.g. "3/8 runs, 1 failed"
        self._start: float | None = None  # the first update: a run's set-up is not its simulated time
        self._last = 0.0
        self._done0 = 0.0
        self._bar = None
        if mode == "bar":
            from tqdm import tqdm

            columns, lines = _terminal_size(self.stream)
            digits = self.decimals
            self._bar = tqdm(total=self.total, desc=desc, file=self.stream, ncols=columns, nrows=lines,
                             bar_format=f"{{desc}}: {{percentage:3.0f}}%|{{bar}}| {{n:.{digits}f}}/{{total:.{digits}f}} "
                                        f"{unit} [{{elapsed}}<{{remaining}}{{postfix}}]", mininterval=BAR_INTERVAL_S,
                             delay=BAR_DELAY_S)

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, exc_type, *exc) -> None:
        # the work failed: its error is the last line (bad input is one line), not a last progress line
        self.close(last_line=exc_type is None)

    def elapsed_s(self) -> float:
        return 0.0 if self._start is None else self.clock() - self._start

    def rate(self) -> float:
        """Simulated seconds per wall second so far (the real-time factor)."""
        elapsed = self.elapsed_s()
        return (self.done - self._done0) / elapsed if elapsed > 0 else 0.0

    def remaining_s(self) -> float | None:
        rate = self.rate()
        return (self.total - self.done) / rate if rate > 0 else None

    def update(self, done: float, note: str | None = None) -> None:
        """The run has simulated `done` seconds of `total`."""
        self.done = min(float(done), self.total)
        if note is not None:
            self.note = note
        if self.mode == "none":
            return
        now = self.clock()
        if self._start is None:
            self._start, self._last, self._done0 = now, now, self.done
            if self._bar is not None:  # tqdm's clock too (its time left from the run's rate), without a redraw
                self._bar.total = self.total
                self._bar.start_t = self._bar.last_print_t = self._bar._time()
        if self.mode == "bar":
            if now - self._last >= BAR_INTERVAL_S:
                self._last = now
                self._draw_bar()
        elif now - self._last >= self.line_interval_s:
            self._last = now
            self._line()

    def advance(self, seconds: float, note: str | None = None) -> None:
        self.update(self.done + seconds, note)

    def _rate_text(self) -> str:
        rate = self.rate()
        return f"{rate:.2f}x real time" if self.unit == SIMULATED else f"{rate * 60:.1f} {self.unit}/min"

    def _draw_bar(self) -> None:
        bar = self._bar
        if bar.total != self.total:  # a total known only once the work started (an export's frames)
            bar.total = self.total
        bar.set_postfix_str(self._rate_text() + (f", {self.note}" if self.note else ""), refresh=False)
        bar.update(self.done - bar.n)

    def _line(self) -> None:
        left = self.remaining_s()
        pct = 100.0 * self.done / self.total if self.total > 0 else 100.0
        amount = f"{self.done:.{self.decimals}f}/{self.total:.{self.decimals}f}"
        text = (f"{self.desc + ': ' if self.desc else ''}{amount} {self.unit} ({pct:.0f} %), "
                f"{self._rate_text()}, {_duration(self.elapsed_s())} elapsed, "
                f"{'?' if left is None else _duration(left)} left" + (f", {self.note}" if self.note else ""))
        print(text, file=self.stream, flush=True)

    def close(self, last_line: bool = True) -> None:
        if self._bar is not None:
            self._draw_bar()
            self._bar.refresh()  # the last state even of a run shorter than the bar's delay
            self._bar.close()
            self._bar = None
        elif self.mode == "lines" and self.done > 0 and last_line:
            self._line()
        self.mode = "none"

"""The campaign's output folder: one folder per run, resume, and the table of all runs.

    runs/<key>/summary.json   the sim's summary (present only for a run that completed)
    runs/<key>/run.json       the campaign's record: status, error, CPU and wall seconds, where it ran
    runs.csv                  one row per run of the grid

A run's folder is written under a temporary name and renamed into place, so a campaign killed mid-write
never leaves a summary that resume would take for a finished run. A failed run has run.json only: a
rerun tries it again.
"""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
from pathlib import Path

from heavylift.virtual_bus.rig.campaign.grid import AXES, Run

RESULT_COLUMNS = ("max_tracking_error_m", "rms_tracking_error_m", "tracking_ok", "inserted", "insertion_error_m",
                  "success", "sim_seconds", "real_time_factor")
RECORD_COLUMNS = ("cpu_seconds", "wall_seconds", "status", "error", "worker", "pid", "host", "resumed")
COLUMNS = ("key", *(a.name for a in AXES), "seed", *RESULT_COLUMNS, *RECORD_COLUMNS)


class Store:
    def __init__(self, out: Path):
        self.out = out
        self.runs = out / "runs"

    def folder(self, run: Run) -> Path:
        return self.runs / run.key

    def done(self, run: Run) -> bool:
        return (self.folder(run) / "summary.json").is_file()

    def _put(self, run: Run, files: dict[str, dict]) -> None:
        from heavylift.virtual_bus.rig.report import write_summary

        tmp = self.runs / f".{run.key}.partial"
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir(parents=True)
        for name, data in files.items():
            if name == "summary.json":
                write_summary(tmp, data)  # the sim's own writer: numpy values as plain numbers
            else:
                (tmp / name).write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
        shutil.rmtree(self.folder(run), ignore_errors=True)  # an earlier failure's record
        os.replace(tmp, self.folder(run))

    def record_ok(self, run: Run, result: dict) -> None:
        record = {k: result[k] for k in ("cpu_seconds", "wall_seconds", "worker", "pid", "host")}
        self._put(run, {"summary.json": result["summary"], "run.json": {**run.as_dict(), **record, "status": "ok"}})

    def record_failure(self, run: Run, error: str) -> None:
        self._put(run, {"run.json": {**run.as_dict(), "status": "failed", "error": error}})

    def row(self, run: Run, *, resumed: bool = False) -> dict:
        """The run's row of runs.csv from its folder (status "missing" if it has none)."""
        folder = self.folder(run)
        row = {"key": run.key, **run.as_dict(), "status": "missing", "resumed": resumed}
        if (folder / "run.json").is_file():
            row.update(json.loads((folder / "run.json").read_text()))
        if (folder / "summary.json").is_file():
            summary = json.loads((folder / "summary.json").read_text())
            row.update({k: summary.get(k) for k in RESULT_COLUMNS if k in summary})
            row["success"] = bool(summary["tracking_ok"] and summary["inserted"])
            row["status"] = "ok"
        return {k: row.get(k, "") for k in COLUMNS}

    def write_table(self, rows: list[dict]) -> Path:
        path = self.out / "runs.csv"
        with open(path, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=COLUMNS)
            writer.writeheader()
            writer.writerows(rows)
        return path


def read_table(path: Path) -> list[dict]:
    """runs.csv back as rows with numbers and booleans (what report.py and the tests read)."""
    def value(text: str):
        if text in ("True", "False"):
            return text == "True"
        try:
            number = float(text)
        except ValueError:
            return text
        return int(number) if number.is_integer() and "." not in text and "e" not in text else number

    with open(path, newline="") as f:
        return [{k: value(v) for k, v in row.items()} for row in csv.DictReader(f)]


def finite(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)

"""Report build speed: ``aerorep build`` of the supersonic example, everything included.

Target (issue 7): under 10 s on the project's 2-core machine for
vehicles/sounding_rocket_m4.yaml with the PDF and every data file. Each run is a fresh
Python process, as a user's ``aerorep build`` is, so the imports (numpy, matplotlib,
WeasyPrint, ...) are counted. Inside it the build's progress callback marks the stages;
a stage's time runs from its message to the next one; the data files and the writing of
the folder, which have no message of their own, are marked by wrapping the two functions.
The build runs in up to 2 processes as ``aerorep build`` does (aerorep.parallel): the
PDF's process is forked first and loads WeasyPrint while aerorep is imported; the drag-loss
studies and the dispersed flights run beside the flight; the PDF is laid out while the
figures are drawn and each page is drawn as its figures arrive. ``--jobs 1`` measures the
one-process build.
The machine's speed varies by a third from hour to hour (other virtual machines on the
host), so a speed gauge is printed beside the times: a pure-Python loop of 2e7 additions
(lower is faster); compare builds run at similar gauges.
Prints each stage and the total, median of 3 runs; nothing is asserted.
Run: python benchmarks/bench_build.py [VEHICLE.yaml] [--runs N] [--jobs N]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = ROOT / "vehicles" / "sounding_rocket_m4.yaml"
TARGET_S = 10.0


def one_run(vehicle_file: Path, out: Path, jobs: int | None) -> list[tuple[str, float]]:
    """One build in this process; returns (stage, seconds) in order."""
    stages: list[tuple[str, float]] = []
    mark = time.perf_counter()

    def stage(name: str) -> None:
        nonlocal mark
        now = time.perf_counter()
        if stages:
            stages[-1] = (stages[-1][0], now - mark)
        stages.append((name, 0.0))
        mark = now

    stage("import aerorep")
    import aerorep
    from aerorep import parallel
    from aerorep.report.pdf import pdf_renderer

    # as `aerorep build` does: the PDF's process is forked (and loads WeasyPrint) before the
    # rest of aerorep is imported and the vehicle file is read
    with parallel.lanes(jobs), pdf_renderer(True) as pdf:
        from aerorep import build
        from aerorep.build import build_report

        # The build has no messages of its own for these two steps: mark them too.
        def marked(name, step):
            def wrapper(*args, **kwargs):
                stage(name)
                return step(*args, **kwargs)
            return wrapper

        build.data_files = marked("data files (coefficients.csv, drag.csv, ...)",
                                  build.data_files)
        build.write_folder_atomically = marked("writing the report folder",
                                               build.write_folder_atomically)
        stage("load and check the vehicle file")
        vehicle = aerorep.load_vehicle(vehicle_file)
        build_report(vehicle, out, pdf=pdf, progress=stage, jobs=jobs)
    stage("done")
    stages.pop()
    return stages


def speed_gauge() -> float:
    """Seconds for a pure-Python loop of 2e7 additions (one core): the machine's speed."""
    start = time.perf_counter()
    total = 0
    for i in range(20_000_000):
        total += i
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("vehicle", nargs="?", type=Path, default=DEFAULT)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--jobs", type=int, default=None,
                        help="processes (default: aerorep's own choice, 2 on 2 cores)")
    parser.add_argument("--once", type=Path, help=argparse.SUPPRESS)  # worker: out folder
    args = parser.parse_args()
    if args.once:
        print(json.dumps(one_run(args.vehicle, args.once, args.jobs)))
        return

    runs: list[list[tuple[str, float]]] = []
    walls: list[float] = []
    gauges = [speed_gauge()]
    with tempfile.TemporaryDirectory(prefix="bench-build-") as tmp:
        for i in range(args.runs):
            start = time.perf_counter()
            done = subprocess.run([sys.executable, __file__, str(args.vehicle), "--once",
                                   str(Path(tmp) / f"run{i}")]
                                  + ([] if args.jobs is None else ["--jobs", str(args.jobs)]),
                                  check=True, capture_output=True, text=True)
            walls.append(time.perf_counter() - start)
            runs.append([tuple(s) for s in json.loads(done.stdout.splitlines()[-1])])
            files = sorted(p.name for p in (Path(tmp) / f"run{i}").iterdir())
    gauges.append(speed_gauge())
    names = [name for name, _ in runs[0]]
    from aerorep import parallel

    jobs = args.jobs if args.jobs is not None else parallel.available_jobs()
    print(f"aerorep build {args.vehicle.relative_to(ROOT) if args.vehicle.is_relative_to(ROOT) else args.vehicle}"
          f" (PDF included), {jobs} process(es), median of {args.runs} runs, each a fresh "
          "process. With more than one, the stages overlap: a stage's time is the main "
          "process's, and waiting for a worker counts where it waits:")
    width = max(len(n) for n in names)
    for k, name in enumerate(names):
        times = [run[k][1] for run in runs if len(run) > k]
        print(f"  {name:<{width}}  {statistics.median(times):6.2f} s"
              f"   (runs: {', '.join(f'{t:.2f}' for t in times)})")
    totals = [sum(t for _, t in run) for run in runs]
    total = statistics.median(totals)
    wall = statistics.median(walls)
    print(f"  {'total inside Python':<{width}}  {total:6.2f} s")
    print(f"  {'wall, with interpreter start':<{width}}  {wall:6.2f} s"
          f"   (runs: {', '.join(f'{t:.2f}' for t in walls)}; target {TARGET_S:.0f} s: "
          f"{'met' if wall < TARGET_S else 'NOT met'}, {wall / TARGET_S:.2f} of it)")
    print(f"  files written: {', '.join(files)}")
    print(f"  speed gauge before and after: {gauges[0]:.2f} s, {gauges[1]:.2f} s "
          "(a pure-Python loop: lower is a faster machine)")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Every speed and memory figure of the simulator, an older build against this one, in one run.

    python3 tools/bench/before_after.py --old OLD [--sweep-old SWEEP_OLD] [--new build] [--repeats 2]

OLD and SWEEP_OLD are the roots of two other checkouts, each built in its own build/ (Release):
OLD is the version the kernel, dynamics, ring and default-job figures are held against, SWEEP_OLD
(default OLD) the one the sweep engine is. Each binary runs from its own checkout, with its own
configs/. The two builds alternate, `--repeats` times each, so that both see the same load; a
program's CPU time (user + system) and peak memory come from GNU time, never from the wall
clock. The table is printed as Markdown for tools/bench/BENCHMARK_LOG.md; speed is reported
here, never asserted in a test.

What it runs (tools/README.md, "Benchmarks"):
- kernel_bench: events per CPU second; the hold model of the new build is the same run's yardstick.
- dynamics_bench: CPU time per PUMA 560 torque call against KDL's RNE in the same binary.
- ring_bench: tsim against SimGrid, rings of 1000 (both builds) and 10 000 (the new one, which has
  --sizes), and the new build's peak memory at 10 000 (SimGrid's platform included).
- the default job at 1000 samples: CPU time, peak memory, and events per CPU second from its JSON.
- the sweep benchmark without shared simulations, --jobs 2: CPU time and peak memory; the tables
  are compared value by value in the columns both versions write (a newer one may add columns).
- the 10^4-transputer torus experiment of configs/bench/ (the new build only).
"""
import argparse
import csv
import io
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path


def run_timed(argv, cwd):
    """Runs argv in cwd under GNU time (a small parent, so that the peak memory is the program's
    own and not that of a forked Python); returns (CPU seconds, peak RSS in MiB, its stdout)."""
    with tempfile.NamedTemporaryFile("r") as usage, tempfile.TemporaryFile("w+") as err, \
            tempfile.TemporaryFile("w+") as captured:
        proc = subprocess.run(["/usr/bin/time", "-f", "%U %S %M", "-o", usage.name, *map(str, argv)], cwd=cwd,
                              stdout=captured, stderr=err, text=True)
        if proc.returncode != 0:
            err.seek(0)
            sys.exit(f"before_after.py: {' '.join(map(str, argv))} (in {cwd}) exited {proc.returncode}:\n{err.read()}")
        user, system, kib = usage.read().split()[-3:]
        captured.seek(0)
        return float(user) + float(system), int(kib) / 1024, captured.read()


def same_table(a, b):
    """Whether two CSV tables hold the same values in the columns they share (a newer version may
    have added columns); "byte-identical" when they are the same bytes."""
    if a == b:
        return "byte-identical"
    def rows(table):  # an older table may open with its identity as a comment line
        return list(csv.DictReader(line for line in io.StringIO(table.decode()) if not line.startswith("#")))

    ra, rb = rows(a), rows(b)
    shared = [c for c in (ra[0].keys() if ra else []) if rb and c in rb[0]]
    if len(ra) == len(rb) and all(x[c] == y[c] for x, y in zip(ra, rb) for c in shared):
        added = [c for c in rb[0] if c not in ra[0]] if rb else []
        return f"the same in all {len(shared)} shared columns (added: {', '.join(added) or 'none'})"
    return "DIFFER"


def load():
    return " ".join(Path("/proc/loadavg").read_text().split()[:3])


def bench_json(binary, cwd, extra=()):
    _, _, text = run_timed([binary, "--benchmark_format=json", *extra], cwd)
    return json.loads(text)["benchmarks"]


def kernel_rates(build, cwd):
    """events_per_s of each kernel_bench benchmark, by name."""
    return {b["name"]: b["events_per_s"] for b in bench_json(build / "tools/bench/kernel_bench", cwd)}


def dynamics_times(build, cwd):
    """Median CPU time per call (ns) of each dynamics_bench benchmark, by name."""
    rows = bench_json(build / "tools/bench/dynamics_bench", cwd,
                      ["--benchmark_min_time=1", "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true"])
    return {b["run_name"]: b["cpu_time"] for b in rows if b.get("aggregate_name") == "median"}


def ring_lines(build, cwd, sizes):
    argv = [build / "tools/bench/ring_bench"] + ([f"--sizes={sizes}"] if sizes else [])
    _, _, text = run_timed(argv, cwd)
    return [line for line in text.splitlines() if line.startswith("ring of")]


def events_of(report):
    """The sum of every `events` field of a `tsim run --format json` report."""
    if isinstance(report, dict):
        return sum(v if k == "events" else events_of(v) for k, v in report.items())
    if isinstance(report, list):
        return sum(events_of(v) for v in report)
    return 0


def median(values):
    return statistics.median(values)


def fmt_all(values, digits=2):
    return ", ".join(f"{v:.{digits}f}" for v in values)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--old", required=True, type=Path, help="root of the older checkout (built in OLD/build)")
    p.add_argument("--sweep-old", type=Path, help="root of the checkout the sweep engine is held against (default OLD)")
    p.add_argument("--new", type=Path, default=Path("."), help="root of this checkout (default .)")
    p.add_argument("--repeats", type=int, default=2, help="runs of each build per benchmark (default 2)")
    a = p.parse_args()
    old, new = a.old.resolve(), a.new.resolve()
    sweep_old = (a.sweep_old or a.old).resolve()
    builds = {"old": (old / "build", old), "new": (new / "build", new)}
    rows = []
    print(f"{os.cpu_count()} cores; load average (1, 5, 15 min) before: {load()}", flush=True)

    # Kernel benchmark.
    kernel = {"old": [], "new": []}
    for _ in range(a.repeats):
        for name, (build, cwd) in builds.items():
            kernel[name].append(kernel_rates(build, cwd))
    hold = [r["hold_model/1000"] / 1e6 for r in kernel["new"]]
    rows.append(("hold model (`std::priority_queue`, 1000 pending), M events/s", "", fmt_all(hold, 1), "1"))
    for bench in ("transputer_ping_pong/200000", "transputer_commstime/100000", "kernel_ping_pong/1000000"):
        before = [r[bench] / 1e6 for r in kernel["old"]]
        after = [r[bench] / 1e6 for r in kernel["new"]]
        ratio = ", ".join(f"{x / h:.2f}x" for x, h in zip(after, hold))
        rows.append((f"`{bench}`, M events/s (after / hold model)", fmt_all(before, 1), fmt_all(after, 1), ratio))
    print("kernel benchmark done", flush=True)

    # Dynamics benchmark.
    dyn = {name: dynamics_times(build, cwd) for name, (build, cwd) in builds.items()}
    ratio = {name: d["tsim_dynamics"] / d["kdl_rne"] for name, d in dyn.items()}
    rows.append(("`tsim_dynamics` / `kdl_rne` in the same binary, ns per call (median of 5)",
                 f"{dyn['old']['tsim_dynamics']:.0f} / {dyn['old']['kdl_rne']:.0f} = {ratio['old']:.2f}x KDL",
                 f"{dyn['new']['tsim_dynamics']:.0f} / {dyn['new']['kdl_rne']:.0f} = {ratio['new']:.2f}x KDL", ""))
    print("dynamics benchmark done", flush=True)

    # Ring benchmark.
    before = {line.split(":")[0]: line.split(": ", 1)[1] for line in ring_lines(*builds["old"], None)}
    for line in ring_lines(*builds["new"], "1000,10000"):
        ring, figures = line.split(": ", 1)
        rows.append((ring, before.get(ring, ""), figures, ""))
    _, rss, _ = run_timed([builds["new"][0] / "tools/bench/ring_bench", "--sizes=10000", "--benchmark_filter=tsim_ring"], new)
    rows.append(("ring of 10 000, peak memory (tsim and SimGrid's platform), MiB", "", f"{rss:.1f}", ""))
    print("ring benchmark done", flush=True)

    # The default job at 1000 samples.
    job = ["run", "configs/experiments/fast9_puma560.json", "--samples", "1000", "--format", "json"]
    cpu = {"old": [], "new": []}
    peak = {"old": 0.0, "new": 0.0}
    reports = {}
    for _ in range(max(a.repeats, 5)):
        for name, (build, cwd) in builds.items():
            t, rss, text = run_timed([build / "tools/tsim/tsim", *job], cwd)
            cpu[name].append(t)
            peak[name] = max(peak[name], rss)
            reports[name] = text
    events = {name: events_of(json.loads(text)) for name, text in reports.items()}
    rows.append(("default job at 1000 samples, CPU s (median)", f"{median(cpu['old']):.3f}", f"{median(cpu['new']):.3f}",
                 f"{median(cpu['old']) / median(cpu['new']):.2f}x less"))
    rows.append(("default job, events (JSON)", f"{events['old']}", f"{events['new']}",
                 "same" if events["old"] == events["new"] else "DIFFER"))
    rows.append(("default job, M events per CPU s", f"{events['old'] / median(cpu['old']) / 1e6:.1f}",
                 f"{events['new'] / median(cpu['new']) / 1e6:.1f}", ""))
    rows.append(("default job, JSON report", "", "", "byte-identical" if reports["old"] == reports["new"] else "DIFFER"))
    rows.append(("default job, peak memory MiB", f"{peak['old']:.1f}", f"{peak['new']:.1f}", ""))
    for experiment in sorted((new / "configs/experiments").glob("*.json")):
        relative = experiment.relative_to(new)
        if not (old / relative).exists():
            continue
        texts = [run_timed([build / "tools/tsim/tsim", "run", relative, "--format", "json"], cwd)[2] for build, cwd in builds.values()]
        rows.append((f"`tsim run {relative} --format json`", "", "", "byte-identical" if texts[0] == texts[1] else "DIFFER"))
    print("default job done", flush=True)

    # The sweep engine without shared simulations.
    with tempfile.TemporaryDirectory() as scratch:
        tables = {}
        sweep = {}
        for name, (build, cwd) in (("old", (sweep_old / "build", sweep_old)), ("new", builds["new"])):
            table = Path(scratch) / f"{name}.csv"
            flags = ["--no-share"] if name == "new" else []
            argv = [build / "tools/tsim/tsim", "sweep", "configs/sweeps/benchmark_1000.json", "--jobs", "2", "--out", table, *flags]
            help_text = run_timed([build / "tools/tsim/tsim", "sweep", "--help"], cwd)[2]
            if name == "old" and "--no-share" in help_text:
                argv.append("--no-share")
            sweep[name] = run_timed(argv, cwd)
            tables[name] = table.read_bytes()
        rows.append((f"sweep benchmark_1000 --jobs 2, no sharing, CPU s ({sweep_old.name} against this)",
                     f"{sweep['old'][0]:.1f}", f"{sweep['new'][0]:.1f}", f"{sweep['old'][0] / sweep['new'][0]:.2f}x less"))
        rows.append(("sweep, peak memory MiB; table", f"{sweep['old'][1]:.1f}", f"{sweep['new'][1]:.1f}",
                     same_table(tables["old"], tables["new"])))
        if sweep_old != old:  # the table and CPU time of OLD too
            table = Path(scratch) / "old2.csv"
            build, cwd = builds["old"]
            t, rss, _ = run_timed([build / "tools/tsim/tsim", "sweep", "configs/sweeps/benchmark_1000.json", "--jobs", "2",
                                   "--no-share", "--out", table], cwd)
            rows.append((f"sweep, no sharing, CPU s ({old.name} against this); table", f"{t:.1f}", f"{sweep['new'][0]:.1f}",
                         f"{t / sweep['new'][0]:.2f}x less; " + same_table(table.read_bytes(), tables["new"])))
    print("sweep done", flush=True)

    # The 10^4-transputer torus.
    t, rss, text = run_timed([builds["new"][0] / "tools/tsim/tsim", "run", "configs/bench/arm256_torus100x100.json", "--format", "json"], new)
    rows.append(("10^4-transputer torus (configs/bench/arm256_torus100x100.json): CPU s, MiB, events", "",
                 f"{t:.2f} s, {rss:.1f} MiB, {events_of(json.loads(text))}", ""))

    print(f"load average after: {load()}\n")
    print(f"| what | before ({old.name}) | after ({new.name}) | ratio |")
    print("|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    main()

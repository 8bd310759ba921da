#!/usr/bin/env python3
"""The soak run's checks (bench/soak/run.sh), from what the simulated MCU
logged, the fault windows, the recorder's files and the services' memory:

  check_soak.py --session UPLINK:DOWNLINK ... --windows FILE --recorded CSV
      --recordings-summary FILE --realtime-minus-monotonic-ns N --processes CSV
      [--device-id right_shank] [--min-valid-percent 99.9]

Each IMU sample of the device that the MCU sent (device index 0, the one its
uplink log holds) belongs to the first fault window its send time falls in,
else to "steady". Per window: sent, answered valid, answered only invalid
(with the reason bits: at mode changes the services say so when unsure),
never answered, missing from the recordings, and the longest time without a
valid answer. Exit 1 unless: outside the windows every sample answered, at
least --min-valid-percent valid, none missing from the recordings; no valid
answer older than 30 ms by the bridge's stamp anywhere;
every file readable (cut only where a fault explains it); every service
process that ran 3 min or more within 5 % of its memory after its first minute
(the least-squares slope from there is printed), with no more open file
descriptors or threads at its end than at most in its first 3 minutes. The processes
CSV has a row per process and sample: monotonic ns, service, pid, resident
KiB, file descriptors, threads.
"""
import argparse
import collections
import csv
import sys

MAX_BRIDGE_AGE_US = 30_000
FLAT_MEMORY_RATIO = 1.05
MIN_LIFETIME_NS = 180 * 10**9
BASELINE_AFTER_NS = 60 * 10**9


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load_windows(path):
    windows = []
    with open(path) as f:
        for line in f:
            name, start, end = line.split()
            windows.append((name, int(start), int(end)))
    return windows


def window_of(send_ns, windows):
    for name, start, end in windows:
        if start <= send_ns < end:
            return name
    return "steady"


def recorded_by_time(path, device_id, offset_ns):
    """(monotonic ns, seq) of every recorded sample of the device, sorted."""
    samples = [(int(r["host_time_ns"]) - offset_ns, int(r["seq"])) for r in rows(path) if r["device_id"] == device_id]
    return sorted(samples)


def longest_outages(valid_times, windows):
    """Per window kind, the longest time without a valid answer inside one of its windows (s)."""
    valid_times.sort()
    longest = collections.defaultdict(float)
    for name, start, end in windows:
        inside = [t for t in valid_times if start <= t < end]
        edges = [start] + inside + [end if not inside else inside[-1]]
        gap = max(b - a for a, b in zip(edges, edges[1:]))
        longest[name] = max(longest[name], gap / 1e9)
    return longest


def check_sessions(args, windows, recorded):
    tally = collections.defaultdict(collections.Counter)
    valid_times = []
    stale = 0
    for spec in args.session:
        uplink, downlink = spec.split(":")
        sent = [(int(r["seq"]), int(r["send_monotonic_ns"])) for r in rows(uplink) if r["sent"] == "1"]
        if not sent:
            continue
        valid, answered = set(), set()
        for r in rows(downlink):
            if r["device_index"] != "0":
                continue
            seq = int(r["source_seq"])
            answered.add(seq)
            if r["valid"] == "1":
                valid.add(seq)
                valid_times.append(int(r["receive_monotonic_ns"]))
                stale += int(r["age_us"]) > MAX_BRIDGE_AGE_US
        first_ns, last_ns = sent[0][1] - 10**9, sent[-1][1] + 10**9
        in_recordings = {seq for t, seq in recorded if first_ns <= t <= last_ns}
        for seq, send_ns in sent:
            counts = tally[window_of(send_ns, windows)]
            counts["sent"] += 1
            counts["valid"] += seq in valid
            counts["invalid only"] += seq in answered and seq not in valid
            counts["unanswered"] += seq not in answered
            counts["not recorded"] += seq not in in_recordings
    return tally, stale, longest_outages(valid_times, windows)


def check_files(path, windows):
    lines = [line.strip() for line in open(path) if line.strip()]
    cut = [line for line in lines if "cut:" in line or "undecodable" in line or "gait-recorded-samples:" in line]
    allowed = sum(1 for name, _, _ in windows if name in ("kill_recorder", "disk_full"))
    return len(lines), cut, allowed


Process = collections.namedtuple("Process", "service pid minutes baseline end peak slope_kib_per_h fds threads")


def slope_per_hour(samples):
    """Least-squares slope of (ns, value) samples, per hour."""
    n = len(samples)
    mean_t = sum(t for t, _ in samples) / n
    mean_v = sum(v for _, v in samples) / n
    spread = sum((t - mean_t) ** 2 for t, _ in samples)
    if spread == 0:
        return 0.0
    return sum((t - mean_t) * (v - mean_v) for t, v in samples) / spread * 3600e9


def check_processes(path):
    by_process = collections.defaultdict(list)
    for row in csv.reader(open(path)):
        t, service, pid, rss = row[:4]
        fds, threads = row[4:6] if len(row) >= 6 else (-1, -1)  # an older run's file: memory only
        by_process[(service, pid)].append((int(t), int(rss), int(fds), int(threads)))
    results = []
    for (service, pid), samples in sorted(by_process.items()):
        samples.sort()
        lifetime = samples[-1][0] - samples[0][0]
        if lifetime < MIN_LIFETIME_NS:
            continue
        first = next(s for s in samples if s[0] >= samples[0][0] + BASELINE_AFTER_NS)
        after_first_minute = [(t, rss) for t, rss, _, _ in samples if t >= first[0]]
        # Counts move with the link (the serial port closes while the MCU is away): a leak is an end above
        # the highest count of the first minutes.
        early = [s for s in samples if s[0] <= samples[0][0] + MIN_LIFETIME_NS]
        results.append(Process(service, pid, lifetime / 60e9, first[1], samples[-1][1], max(s[1] for s in samples),
                               slope_per_hour(after_first_minute), (max(s[2] for s in early), samples[-1][2]),
                               (max(s[3] for s in early), samples[-1][3])))
    return results


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--session", action="append", required=True, help="UPLINK_CSV:DOWNLINK_CSV, in order")
    parser.add_argument("--windows", required=True)
    parser.add_argument("--recorded", required=True)
    parser.add_argument("--recordings-summary", required=True)
    parser.add_argument("--realtime-minus-monotonic-ns", type=int, required=True)
    parser.add_argument("--processes", required=True, help="CSV: ns, service, pid, resident KiB, fds, threads")
    parser.add_argument("--device-id", default="right_shank")
    parser.add_argument("--min-valid-percent", type=float, default=99.0)
    args = parser.parse_args()

    windows = load_windows(args.windows)
    recorded = recorded_by_time(args.recorded, args.device_id, args.realtime_minus_monotonic_ns)
    tally, stale, outages = check_sessions(args, windows, recorded)
    failures = []

    print(f"samples of {args.device_id} by window ({len(args.session)} MCU sessions, {len(windows)} windows)")
    columns = ["sent", "valid", "invalid only", "unanswered", "not recorded"]
    print(f"{'window':<20}" + "".join(f"{c:>14}" for c in columns) + f"{'valid %':>10}{'longest without valid':>23}")
    per_name = collections.defaultdict(collections.Counter)
    for name, counts in tally.items():
        per_name[name].update(counts)
    counts_by_kind = collections.Counter(name for name, _, _ in windows)
    for name in sorted(per_name, key=lambda n: (n == "steady", n)):
        c = per_name[name]
        label = name if name == "steady" else f"{name} x{counts_by_kind[name]}"
        share = 100.0 * c["valid"] / c["sent"] if c["sent"] else float("nan")
        outage = f"{outages[name]:.2f} s" if name in outages else ""
        print(f"{label:<20}" + "".join(f"{c[k]:>14}" for k in columns) + f"{share:>10.3f}{outage:>23}")
    steady = per_name["steady"]
    steady_share = 100.0 * steady["valid"] / steady["sent"] if steady["sent"] else 0.0
    if steady["unanswered"]:
        failures.append(f"{steady['unanswered']} samples outside the fault windows got no answer at all")
    if steady_share < args.min_valid_percent:
        failures.append(f"outside the fault windows only {steady_share:.3f} % answered valid")
    if steady["not recorded"]:
        failures.append(f"{steady['not recorded']} samples outside the fault windows are not in the recordings")
    print(f"valid answers older than {MAX_BRIDGE_AGE_US / 1000:.0f} ms by the bridge's stamp: {stale}")
    if stale:
        failures.append(f"{stale} valid answers were stale")

    files, cut, allowed = check_files(args.recordings_summary, windows)
    print(f"recordings: {files} files, {len(cut)} not complete (a recorder kill or a full disk may cut one each: "
          f"{allowed} allowed)")
    for line in cut:
        print(f"  {line}")
    if len(cut) > allowed or any("undecodable" in line or "gait-recorded-samples:" in line for line in cut):
        failures.append("recordings damaged beyond what the faults explain")

    print("each service process that ran 3 min or more: resident memory (KiB) after its first minute and at its "
          "end, its slope from there; file descriptors and threads (most in its first 3 min -> at its end)")
    print(f"{'service':<15}{'pid':>8}{'minutes':>9}{'after 1 min':>13}{'end':>10}{'max':>10}{'end / 1 min':>13}"
          f"{'KiB/h':>9}{'fds':>9}{'threads':>9}")
    processes = check_processes(args.processes)
    if not processes:
        print("  none (a shorter run): memory, file descriptors and threads are not judged")
    for p in processes:
        ratio = p.end / p.baseline
        print(f"{p.service:<15}{p.pid:>8}{p.minutes:>9.1f}{p.baseline:>13}{p.end:>10}{p.peak:>10}{ratio:>13.3f}"
              f"{p.slope_kib_per_h:>9.0f}{'%d->%d' % p.fds:>9}{'%d->%d' % p.threads:>9}")
        if ratio > FLAT_MEMORY_RATIO:
            failures.append(f"{p.service} (pid {p.pid}) grew to {ratio:.3f} x its memory after the first minute")
        if p.fds[1] > p.fds[0]:
            failures.append(f"{p.service} (pid {p.pid}) has {p.fds[1]} file descriptors open, at most {p.fds[0]} early on")
        if p.threads[1] > p.threads[0]:
            failures.append(f"{p.service} (pid {p.pid}) runs {p.threads[1]} threads, at most {p.threads[0]} early on")

    for failure in failures:
        print(f"FAILED: {failure}")
    if not failures:
        print("soak: all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

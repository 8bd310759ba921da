#!/usr/bin/env python3
"""The soak run's checks (bench/soak/run.sh), from what the simulated MCU
logged, the fault windows, the recorder's files and the services' memory:

  check_soak.py --session UPLINK:DOWNLINK ... --windows FILE --recorded CSV
      --recordings-summary FILE --realtime-minus-monotonic-ns N --rss CSV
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
process that ran 3 min or more within 5 % of its memory after its first minute.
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


def check_memory(path):
    by_process = collections.defaultdict(list)
    for t, service, pid, rss in csv.reader(open(path)):
        by_process[(service, pid)].append((int(t), int(rss)))
    results = []
    for (service, pid), samples in sorted(by_process.items()):
        samples.sort()
        lifetime = samples[-1][0] - samples[0][0]
        if lifetime < MIN_LIFETIME_NS:
            continue
        baseline = next(rss for t, rss in samples if t >= samples[0][0] + BASELINE_AFTER_NS)
        results.append((service, pid, lifetime / 60e9, baseline, samples[-1][1], max(r for _, r in samples)))
    return results


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--session", action="append", required=True, help="UPLINK_CSV:DOWNLINK_CSV, in order")
    parser.add_argument("--windows", required=True)
    parser.add_argument("--recorded", required=True)
    parser.add_argument("--recordings-summary", required=True)
    parser.add_argument("--realtime-minus-monotonic-ns", type=int, required=True)
    parser.add_argument("--rss", required=True)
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

    print("resident memory of each service process that ran 3 min or more (KiB)")
    print(f"{'service':<15}{'pid':>8}{'minutes':>9}{'after 1 min':>13}{'end':>10}{'max':>10}{'end / 1 min':>13}")
    for service, pid, minutes, baseline, end, peak in check_memory(args.rss):
        ratio = end / baseline
        print(f"{service:<15}{pid:>8}{minutes:>9.1f}{baseline:>13}{end:>10}{peak:>10}{ratio:>13.3f}")
        if ratio > FLAT_MEMORY_RATIO:
            failures.append(f"{service} (pid {pid}) grew to {ratio:.3f} x its memory after the first minute")

    for failure in failures:
        print(f"FAILED: {failure}")
    if not failures:
        print("soak: all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

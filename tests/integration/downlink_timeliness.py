#!/usr/bin/env python3
"""What reached the MCU in each time window of a run, from gait-mcu-sim's
uplink log (when each sample was sent) and downlink log (each frame it got),
both on CLOCK_MONOTONIC of the one machine:

  downlink_timeliness.py UPLINK_CSV DOWNLINK_CSV --window NAME:FROM_NS:TO_NS ... \
      [--max-valid-age-ms 35]

Per window (samples sent in [FROM, TO)): sent, answered valid, answered only
invalid, never answered; of the valid answers the median, p99 and largest age
at the MCU (received - sent), and the largest age the bridge stamped in the
frame (from its receiving the sample to sending the answer: what its
downlink.max_age_ms bounds). Exit 1 if any valid answer is older than
--max-bridge-age-ms by the bridge's stamp (valid but stale, which must never
happen), or, if given, older than --max-mcu-age-ms at the MCU.
"""
import argparse
import csv
import sys


def load(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def percentile(values, q):
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("uplink")
    parser.add_argument("downlink")
    parser.add_argument("--window", action="append", required=True, help="NAME:FROM_NS:TO_NS")
    parser.add_argument("--max-bridge-age-ms", type=float, default=30.0)
    parser.add_argument("--max-mcu-age-ms", type=float)
    args = parser.parse_args()

    sent_ns = {int(r["seq"]): int(r["send_monotonic_ns"]) for r in load(args.uplink) if r["sent"] == "1"}
    valid_age_ms, bridge_age_ms, answered_invalid = {}, {}, set()
    for r in load(args.downlink):
        seq = int(r["source_seq"])
        if seq not in sent_ns:
            continue  # a watchdog frame (no sample) or one for another device
        if r["valid"] == "1":
            age = (int(r["receive_monotonic_ns"]) - sent_ns[seq]) / 1e6
            valid_age_ms[seq] = max(age, valid_age_ms.get(seq, 0.0))
            bridge_age_ms[seq] = max(int(r["age_us"]) / 1e3, bridge_age_ms.get(seq, 0.0))
        else:
            answered_invalid.add(seq)

    stale = 0
    print(f"{'window':<10} {'sent':>6} {'valid':>7} {'invalid only':>13} {'unanswered':>11} "
          f"{'age median':>11} {'p99':>7} {'max (ms)':>9} {'bridge max':>11}")
    for spec in args.window:
        name, start, end = spec.split(":")
        seqs = [s for s, t in sent_ns.items() if int(start) <= t < int(end)]
        ages = [valid_age_ms[s] for s in seqs if s in valid_age_ms]
        invalid_only = [s for s in seqs if s not in valid_age_ms and s in answered_invalid]
        unanswered = len(seqs) - len(ages) - len(invalid_only)
        bridge_ages = [bridge_age_ms[s] for s in seqs if s in bridge_age_ms]
        if args.max_mcu_age_ms is not None:
            stale += sum(1 for a in ages if a > args.max_mcu_age_ms)
        stale += sum(1 for a in bridge_ages if a > args.max_bridge_age_ms)
        share = 100.0 * len(ages) / len(seqs) if seqs else 0.0
        print(f"{name:<10} {len(seqs):>6} {len(ages):>6} ({share:4.1f} %) {len(invalid_only):>6} "
              f"{unanswered:>11} {percentile(ages, 0.5):>11.2f} {percentile(ages, 0.99):>7.2f} "
              f"{max(ages, default=float('nan')):>9.2f} {max(bridge_ages, default=float('nan')):>11.2f}")
    if stale:
        print(f"FAILED: {stale} valid answers older than {args.max_bridge_age_ms} ms by the bridge's stamp "
              f"(or than --max-mcu-age-ms at the MCU)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

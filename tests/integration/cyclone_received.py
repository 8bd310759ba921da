#!/usr/bin/env python3
"""Every valid downlink answer (by source_seq) against what the Cyclone DDS
subscriber (tests/interop/cyclonedds/gait_subscriber) received.

Usage: cyclone_received.py DOWNLINK_CSV PHASE_CSV MODE_CSV [--received-topics-only]
Exit 0 when there were valid answers and the subscriber got each of them
with the same phase, slope and mode; 1 otherwise. With
--received-topics-only a topic of which the subscriber got no valid sample
is left out (DDS Security between Cyclone DDS 0.10 and Fast DDS 2.9
authenticates only some participants: docs/security.md)."""
import csv
import sys


def valid_rows(path):
    return {int(r["source_seq"]): r for r in csv.DictReader(open(path)) if r["valid"] == "1"}


def phase_differs(p, r):
    return (abs(float(p["phase_percent"]) - float(r["phase_percent"])) > 1e-3
            or abs(float(p["slope_deg"]) - float(r["slope_deg"])) > 1e-3)


def mode_differs(m, r):
    return int(m["mode"]) != int(r["mode"])


def main(downlink_csv, phase_csv, mode_csv, received_topics_only):
    downlink = [r for r in csv.DictReader(open(downlink_csv)) if r["valid"] == "1"]
    topics = {"gait/phase": (valid_rows(phase_csv), phase_differs), "gait/mode": (valid_rows(mode_csv), mode_differs)}
    if received_topics_only:
        topics = {name: topic for name, topic in topics.items() if topic[0]}
    missing = differing = 0
    for r in downlink:
        seq = int(r["source_seq"])
        for received, differs in topics.values():
            if seq not in received:
                missing += 1
            elif differs(received[seq], r):
                differing += 1
    print(f"valid answers at the MCU: {len(downlink)}; at the Cyclone DDS subscriber on "
          f"{', '.join(topics) or 'no topic'}: missing {missing}, different {differing}")
    return 0 if downlink and missing == 0 and differing == 0 else 1


if __name__ == "__main__":
    arguments = [a for a in sys.argv[1:] if a != "--received-topics-only"]
    if len(arguments) != 3:
        sys.exit(__doc__)
    sys.exit(main(*arguments, received_topics_only=len(arguments) < len(sys.argv) - 1))

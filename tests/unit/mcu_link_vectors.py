#!/usr/bin/env python3
"""Checks the example frames of docs/mcu-protocol.md with an implementation
that shares no code with gaitdds: Python's hmac, hashlib and zlib, and COBS
written out here from the page's description.

Version 1: each `payload` line plus its CRC-32 must COBS-encode to the next
`frame` line. Version 2: each `signed` line must start with the version 1
payload of the same message (version byte 2), its `mac` line must be the
first 8 bytes of HMAC-SHA-256 under the `key` line, and signed + mac +
CRC-32 must COBS-encode to the `frame` line.

Usage: mcu_link_vectors.py docs/mcu-protocol.md"""
import hashlib
import hmac
import re
import struct
import sys
import zlib


def cobs_encode(data):
    out, block = bytearray(), bytearray()
    for byte in data:
        if byte == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
            continue
        block.append(byte)
        if len(block) == 254:
            out += b"\xff" + block
            block = bytearray()
    out += bytes([len(block) + 1]) + block
    return bytes(out)


def with_crc(data):
    return data + struct.pack("<I", zlib.crc32(data))


def lines(page):
    """(name, bytes) of every hex line of the page's example blocks, in order."""
    return [(m.group(1), bytes.fromhex(m.group(2)))
            for m in re.finditer(r"^(payload|frame|key|signed|mac) +((?:[0-9A-F]{2} ?)+)$", page, re.M)]


def main(path):
    rows = lines(open(path, encoding="utf-8").read())
    failures, checked, key = [], 0, None
    v1_payloads = {}
    for i, (name, value) in enumerate(rows):
        following = rows[i + 1] if i + 1 < len(rows) else (None, None)
        if name == "key":
            key = value
        elif name == "payload" and following[0] == "frame":
            checked += 1
            v1_payloads[value[0]] = value[:-4]
            if with_crc(value[:-4]) != value or cobs_encode(value) + b"\0" != following[1]:
                failures.append(f"version 1 frame of type 0x{value[0]:02X}")
        elif name == "signed":
            checked += 1
            mac, frame = rows[i + 1][1], rows[i + 2][1]
            v1 = v1_payloads.get(value[0])
            if v1 is None or value[2:len(v1)] != v1[2:] or value[1] != 2 or len(value) != len(v1) + 8:
                failures.append(f"version 2 frame of type 0x{value[0]:02X}: fields differ from version 1")
            if key is None or hmac.new(key, value, hashlib.sha256).digest()[:8] != mac:
                failures.append(f"version 2 frame of type 0x{value[0]:02X}: MAC")
            if cobs_encode(with_crc(value + mac)) + b"\0" != frame:
                failures.append(f"version 2 frame of type 0x{value[0]:02X}: frame bytes")
    print(f"{path}: {checked} example frames checked, {len(failures)} wrong")
    for failure in failures:
        print(f"  wrong: {failure}")
    return 0 if checked >= 4 and not failures else 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))

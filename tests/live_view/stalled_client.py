#!/usr/bin/env python3
"""A Foxglove WebSocket client that subscribes to every channel and then never
reads: a browser tab frozen in the background, a client on a dead Wi-Fi link.
Its receive buffer is made small so that the server notices within seconds.
Usage: stalled_client.py HOST PORT SECONDS
Exit 0 when the server accepted it and it held the connection; 1 otherwise."""
import base64
import json
import os
import socket
import struct
import sys
import time


def masked_text_frame(text):
    payload = text.encode()
    mask = os.urandom(4)
    header = bytes([0x81])  # FIN + text
    if len(payload) < 126:
        header += bytes([0x80 | len(payload)])
    else:
        header += bytes([0x80 | 126]) + struct.pack("!H", len(payload))
    return header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload))


def main():
    host, port, seconds = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    sock.connect((host, port))
    key = base64.b64encode(os.urandom(16)).decode()
    sock.sendall(
        (
            f"GET / HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
            f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n"
            "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n"
        ).encode()
    )
    response = b""
    while b"\r\n\r\n" not in response:
        chunk = sock.recv(4096)
        if not chunk:
            print("stalled_client: the server closed the connection during the handshake")
            return 1
        response += chunk
    status_line = response.split(b"\r\n", 1)[0].decode()
    if " 101 " not in status_line:
        print(f"stalled_client: handshake refused: {status_line}")
        return 1
    subscriptions = [{"id": channel, "channelId": channel} for channel in range(1, 8)]
    sock.sendall(masked_text_frame(json.dumps({"op": "subscribe", "subscriptions": subscriptions})))
    print(f"stalled_client: subscribed to channels 1-7, now not reading for {seconds} s", flush=True)
    time.sleep(seconds)
    sock.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""An OBC written from docs/icd.md alone, on Python spacepackets (PyPI), driving a running IPU.

Usage: service_client.py PORT
Connects to the IPU's nominal SpaceWire-over-TCP link on 127.0.0.1:PORT, and:
  1. pings it (17,1 -> 1,1 17,2 1,7);
  2. uploads a 160 x 160 Lambert sphere rendered here (centre 83.25, 71.5, radius 40 px) in
     large-packet parts (13,9 / 13,10 / 13,11);
  3. asks for CLAMB on it (8,1 function 1) and decodes the 220,1 with struct;
  4. sends a TC with a corrupted CRC and reads the 1,2.
Every TM is parsed with spacepackets.PusTm (CRC checked). Prints one JSON object with the results.
Exit code 3 when a Python module is missing (the Rust test decides whether that fails).
"""

import json
import math
import socket
import struct
import sys

try:
    from spacepackets.ecss import PusTc, PusTm
except ImportError as exc:  # pragma: no cover - reported to the Rust side
    print(f"MISSING_MODULE: {exc}", file=sys.stderr)
    sys.exit(3)

APID = 0x065
IPU_ADDRESS = 0xFE
CX, CY, RADIUS = 83.25, 71.5, 40.0
SUN = (0.5, -0.5, -math.sqrt(0.5))  # unit vector from the body to the Sun, camera frame


class Link:
    """SSDTP2-compatible framing with the ECSS-E-ST-50-53C packet-transfer header."""

    def __init__(self, port):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=30)
        self.buf = b""
        self.seq = 0
        self.unsolicited = []

    def send_packet(self, space_packet):
        spw = bytes([IPU_ADDRESS, 0x02, 0x00, 0x00]) + space_packet
        header = bytes([0x00, 0x00]) + len(spw).to_bytes(10, "big")
        self.sock.sendall(header + spw)

    def tc(self, service, subtype, app=b""):
        tc = PusTc(service=service, subservice=subtype, apid=APID, seq_count=self.seq,
                   source_id=0x77, ack_flags=0b1111, app_data=app)
        self.seq += 1
        raw = tc.pack()
        return raw, raw[:4]

    def _read(self, n):
        while len(self.buf) < n:
            chunk = self.sock.recv(1 << 16)
            if not chunk:
                raise ConnectionError("link closed")
            self.buf += chunk
        out, self.buf = self.buf[:n], self.buf[n:]
        return out

    def recv_tm(self):
        while True:
            header = self._read(12)
            flag, length = header[0], int.from_bytes(header[2:], "big")
            payload = self._read(length)
            if flag != 0x00:
                continue
            assert payload[1] == 0x02, "protocol ID"
            return PusTm.unpack(payload[4:], timestamp_len=7)

    def until_done(self, request_id):
        """TM up to the final verification report of request_id: list of (service, subtype, data).
        Unsolicited TM (events, periodic HK: destination ID 0) is kept apart in self.unsolicited."""
        seen = []
        while True:
            tm = self.recv_tm()
            data = bytes(tm.source_data)
            if tm.service in (3, 5) and tm.pus_tm_sec_header.dest_id == 0:
                self.unsolicited.append((tm.service, tm.subservice))
                continue
            seen.append((tm.service, tm.subservice, data))
            if tm.service == 1 and data[:4] == request_id and tm.subservice in (2, 4, 7, 8):
                return seen


def sphere():
    pixels = bytearray(160 * 160)
    for y in range(160):
        for x in range(160):
            acc = 0.0
            for sy in range(3):
                for sx in range(3):
                    u = (x - 1 / 3 + sx / 3 - CX) / RADIUS
                    v = (y - 1 / 3 + sy / 3 - CY) / RADIUS
                    rr = u * u + v * v
                    if rr < 1.0:
                        n = (u, v, -math.sqrt(1.0 - rr))
                        acc += max(0.0, n[0] * SUN[0] + n[1] * SUN[1] + n[2] * SUN[2])
            pixels[y * 160 + x] = min(255, round(220.0 * acc / 9))
    return bytes(pixels)


def main():
    link = Link(int(sys.argv[1]))
    result = {}

    raw, rid = link.tc(17, 1)
    link.send_packet(raw)
    result["ping"] = [[s, t] for s, t, _ in link.until_done(rid)]

    record = struct.pack(">BBHH", 0, 0, 160, 160) + bytes(6) + sphere()
    chunks = [record[i:i + 8000] for i in range(0, len(record), 8000)]
    upload = []
    for n, chunk in enumerate(chunks, start=1):
        subtype = 9 if n == 1 else (11 if n == len(chunks) else 10)
        raw, rid = link.tc(13, subtype, struct.pack(">HH", 21, n) + chunk)
        link.send_packet(raw)
        upload.append([[s, t] for s, t, _ in link.until_done(rid)])
    result["upload"] = upload

    app = struct.pack(">HHBB3fH", 0x0001, 21, 1, 0, *SUN, 0)
    raw, rid = link.tc(8, 1, app)
    link.send_packet(raw)
    process = link.until_done(rid)
    result["process"] = [[s, t] for s, t, _ in process]
    for s, t, data in process:
        if (s, t) == (220, 1):
            # ICD revision 1.1: after the processing time, the centre's and the range's
            # 1-sigma, the limb fit's RMS residual and coverage (NaN: not computed).
            (image_id, flags, cx, cy, r, rc, rng, peak, us,
             sx, sy, srange, rms, coverage) = struct.unpack(">HH6fI5f", data)
            quality = [None if math.isnan(v) else v for v in (sx, sy, srange, rms, coverage)]
            result["clamb"] = {"image_id": image_id, "flags": flags, "centre": [cx, cy],
                               "radius": r, "coarse_radius": rc, "range_m": rng, "peak": peak,
                               "processing_us": us, "sigma": quality[:2],
                               "sigma_range_m": quality[2], "limb_rms_px": quality[3],
                               "limb_coverage": quality[4]}

    raw, rid = link.tc(17, 1)
    corrupt = raw[:-1] + bytes([raw[-1] ^ 0xFF])
    link.send_packet(corrupt)
    bad = link.until_done(rid)
    result["bad_crc"] = [[s, t, struct.unpack(">H", d[4:6])[0]] for s, t, d in bad]
    result["truth"] = {"centre": [CX, CY], "radius": RADIUS}
    result["unsolicited"] = link.unsolicited
    print(json.dumps(result))


if __name__ == "__main__":
    main()

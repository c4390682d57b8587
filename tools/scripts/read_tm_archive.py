#!/usr/bin/env python3
"""Read an `ipu replay` TM archive (raw CCSDS space packets, back to back) with independent decoders.

Usage: read_tm_archive.py ARCHIVE

Prints one JSON object:
  "spacepackets": every packet unpacked with spacepackets.PusTm (CRC checked, 7-byte CUC time):
                  apid, seq_count, service, subtype, dest, len
  "ccsdspy_220_1": the CLAMB reports (TM 220,1) decoded with ccsdspy's fixed-length decoder, after
                  ccsdspy split the file into packets by their length fields.
Exit 3 when a module is missing (pip install -r tests/python/requirements.txt).
"""
import contextlib
import io
import json
import sys

try:
    with contextlib.redirect_stdout(sys.stderr):  # ccsdspy logs a banner on import
        from spacepackets.ecss import PusTm
        import ccsdspy
        from ccsdspy import PacketField
        from ccsdspy.utils import split_packet_bytes
except ImportError as exc:  # reported to the Rust side
    print(f"MISSING_MODULE: {exc}", file=sys.stderr)
    sys.exit(3)


def spacepackets_walk(data):
    out, pos = [], 0
    while pos < len(data):
        length = 7 + int.from_bytes(data[pos + 4:pos + 6], "big")
        raw = data[pos:pos + length]
        if len(raw) != length:
            raise ValueError(f"truncated packet at byte {pos}")
        tm = PusTm.unpack(raw, timestamp_len=7)  # raises on a CRC error
        out.append({"apid": tm.apid, "seq_count": tm.seq_count, "service": tm.service,
                    "subtype": tm.subservice, "dest": tm.pus_tm_sec_header.dest_id,
                    "len": length})
        pos += length
    return out


def ccsdspy_220_1(data):
    with contextlib.redirect_stdout(sys.stderr):
        packets = split_packet_bytes(io.BytesIO(data))
    clamb = [p for p in packets if p[7:9] == bytes([220, 1])]
    if not clamb:
        return []
    fields = [PacketField(name=f"sec_hdr{i}", data_type="uint", bit_length=16) for i in range(7)]
    fields += [PacketField(name="image_id", data_type="uint", bit_length=16),
               PacketField(name="validity", data_type="uint", bit_length=16)]
    floats = ("cx", "cy", "radius", "coarse", "range", "peak")
    fields += [PacketField(name=n, data_type="float", bit_length=32) for n in floats]
    fields += [PacketField(name="time_us", data_type="uint", bit_length=32),
               PacketField(name="crc", data_type="uint", bit_length=16)]
    with contextlib.redirect_stdout(sys.stderr):
        res = ccsdspy.FixedLength(fields).load(io.BytesIO(b"".join(clamb)))
    names = ("image_id", "validity") + floats + ("time_us",)
    return [{n: (float(res[n][i]) if n in floats else int(res[n][i])) for n in names}
            for i in range(len(clamb))]


def main():
    with open(sys.argv[1], "rb") as f:
        data = f.read()
    print(json.dumps({"spacepackets": spacepackets_walk(data), "ccsdspy_220_1": ccsdspy_220_1(data)}))


if __name__ == "__main__":
    main()

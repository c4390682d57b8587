#!/usr/bin/env python3
"""Independent cross-check of the `pus` crate with Python spacepackets (PyPI) and ccsdspy.

Usage: pus_interop.py TM_FILE
  TM_FILE: JSON list of hex strings, TM packets made by `pus`.
Prints one JSON object on stdout:
  {"tcs": [{"name", "hex"}...]  TCs built here with spacepackets.PusTc from the ICD layouts,
   "tms": [{...decoded fields...}...]  each TM parsed with spacepackets.PusTm (CRC checked)
   and its source data decoded here with struct from the ICD layouts,
   "ccsdspy_220_1": [...]}  the 220,1 reports decoded again with ccsdspy.
Exit code 3 when a Python module is missing (the Rust test decides whether that fails).
"""

import io
import json
import math
import re
import struct
import sys
from pathlib import Path

try:
    import contextlib

    with contextlib.redirect_stdout(sys.stderr):  # ccsdspy logs its banner on import
        from spacepackets.ecss import PusTc, PusTm
        import ccsdspy
        from ccsdspy import PacketField
except ImportError as exc:  # pragma: no cover - reported to the Rust side
    print(f"MISSING_MODULE: {exc}", file=sys.stderr)
    sys.exit(3)

APID = 0x065
ICD = Path(__file__).resolve().parents[2] / "docs" / "icd.md"


def param_types():
    """Parameter ID -> struct format, read from the parameter table of docs/icd.md."""
    fmt = {"bool": "B", "u8": "B", "u16": "H", "u32": "I", "f32": "f"}
    table = {}
    for line in ICD.read_text().splitlines():
        m = re.match(r"\|\s*(0x[0-9A-Fa-f]{4})\s*\|\s*([a-z0-9_]+)\s*\|\s*(bool|u8|u16|u32|f32)\s*\|", line)
        if m:
            table[int(m.group(1), 16)] = fmt[m.group(3)]
    return table


def tc(name, service, subtype, app, seq):
    p = PusTc(service=service, subservice=subtype, apid=APID, seq_count=seq, source_id=0x42,
              ack_flags=0b1111, app_data=app)
    return {"name": name, "hex": p.pack().hex()}


def build_tcs():
    rec = struct.pack(">BBHH", 0, 0, 4, 2) + bytes.fromhex("000f42408000") + bytes(range(8))
    sun = struct.pack(">fff", 0.0, 0.6, 0.8)
    out = [
        tc("ping", 17, 1, b"", 1),
        tc("hk_enable", 3, 5, struct.pack(">HH", 1, 1), 2),
        tc("hk_disable", 3, 6, struct.pack(">HH", 1, 1), 3),
        tc("hk_one_shot", 3, 27, struct.pack(">HHH", 2, 1, 1), 4),
        tc("process_clamb", 8, 1, struct.pack(">HHBB", 1, 7, 1, 0) + sun + struct.pack(">H", 0), 5),
        tc("process_klt", 8, 1, struct.pack(">HHBB", 1, 8, 3, 1) + sun + struct.pack(">H", 7), 6),
        tc("abort", 8, 1, struct.pack(">H", 2), 7),
        tc("delete", 8, 1, struct.pack(">HH", 3, 7), 8),
        tc("first", 13, 9, struct.pack(">HH", 7, 1) + rec[:14], 9),
        tc("intermediate", 13, 10, struct.pack(">HH", 7, 2) + rec[14:17], 10),
        tc("last", 13, 11, struct.pack(">HH", 7, 3) + rec[17:], 11),
        tc("report_params", 20, 1, struct.pack(">HHH", 2, 0x0009, 0x000F), 12),
        tc("report_all", 20, 1, struct.pack(">H", 0), 13),
        tc("set_params", 20, 3, struct.pack(">H", 3) + struct.pack(">HB", 5, 2)
           + struct.pack(">HI", 0x000F, 30000) + struct.pack(">Hf", 0x000A, -0.125), 14),
        tc("uplink_status", 13, 128, struct.pack(">H", 7), 18),
        # CUC 4+2 without P-field: coarse seconds, fine 2^-16 s.
        tc("retrieve_time", 15, 9, struct.pack(">HIHIH", 1, 2_000_000_000, 0x4000,
                                               2_000_000_100, 0), 19),
        # Across the wrap, the widest range: 8192 counts.
        tc("retrieve_seq", 15, 128, struct.pack(">HHH", 1, 0x3FF8, 0x1FF7), 20),
        # The exact maximum: 65 529 octets of application data, a 65 542-octet packet.
        tc("max_size", 13, 10, struct.pack(">HH", 9, 2) + bytes([0x5A]) * (65529 - 4), 15),
        tc("wrong_apid_is_built_below", 17, 1, b"", 16),
        tc("unknown_type", 17, 3, b"", 17),
    ]
    wrong = PusTc(service=17, subservice=1, apid=0x066, seq_count=16, source_id=0x42)
    out[-2] = {"name": "wrong_apid", "hex": wrong.pack().hex()}
    bad_crc = bytearray(PusTc(service=17, subservice=1, apid=APID, seq_count=18).pack())
    bad_crc[-1] ^= 0xFF
    out.append({"name": "bad_crc", "hex": bytes(bad_crc).hex()})
    return out


def cuc_seconds(ts):
    assert ts[0] == 0x1E, f"P-field {ts[0]:#x}"
    n_c, n_f = ((ts[0] >> 2) & 3) + 1, ts[0] & 3
    coarse = int.from_bytes(ts[1:1 + n_c], "big")
    fine = int.from_bytes(ts[1 + n_c:1 + n_c + n_f], "big")
    return coarse + fine / 2 ** (8 * n_f)


def decode_source(service, subtype, d, ptypes):
    if service == 1:
        f = {"request_id": d[:4].hex()}
        if subtype % 2 == 0:
            f["code"] = struct.unpack(">H", d[4:6])[0]
            f["data"] = d[6:].hex()
        else:
            assert len(d) == 4
        return f
    if (service, subtype) == (3, 25):
        sid, = struct.unpack(">H", d[:2])
        return {"sid": sid, "values": list(struct.unpack(">BBBB14I", d[2:]))}
    if service == 5:
        return {"event": struct.unpack(">H", d[:2])[0], "aux": d[2:].hex()}
    if (service, subtype) == (13, 16):
        t, r = struct.unpack(">HH", d)
        return {"transaction_id": t, "reason": r}
    if (service, subtype) == (13, 129):
        t, state, part, received, declared, reason = struct.unpack(">HBHIIH", d)
        return {"transaction_id": t, "state": state, "last_part": part, "received": received,
                "declared": declared, "reason": reason}
    if (service, subtype) == (15, 129):
        store, replayed, stored, oldest, newest, dropped = struct.unpack(">5HI", d)
        return {"store_id": store, "replayed": replayed, "stored": stored, "oldest": oldest,
                "newest": newest, "dropped": dropped}
    if (service, subtype) == (17, 2):
        assert d == b""
        return {}
    if (service, subtype) == (20, 2):
        n, = struct.unpack(">H", d[:2])
        pos, values = 2, []
        for _ in range(n):
            pid, = struct.unpack(">H", d[pos:pos + 2])
            fmt = ">" + ptypes[pid]
            v, = struct.unpack(fmt, d[pos + 2:pos + 2 + struct.calcsize(fmt)])
            values.append([pid, v])
            pos += 2 + struct.calcsize(fmt)
        assert pos == len(d)
        return {"values": values}
    if (service, subtype) == (220, 1):
        # Revision 1.1: the 32 bytes of revision 1.0, then five quality f32 (NaN: not computed).
        v = struct.unpack(">HH6fI5f", d)
        quality = [None if math.isnan(q) else q for q in v[9:14]]
        return {"image_id": v[0], "validity": v[1], "floats": list(v[2:8]), "time_us": v[8],
                "quality": quality}
    if (service, subtype) == (220, 2):
        v = struct.unpack(">HH2f3I", d)
        return {"image_id": v[0], "validity": v[1], "centre": list(v[2:4]),
                "lit": v[4], "masked": v[5], "time_us": v[6]}
    if (service, subtype) == (220, 3):
        img, ref, val, n = struct.unpack(">4H", d[:8])
        feats = [list(struct.unpack(">5f", d[8 + 20 * i:28 + 20 * i])) for i in range(n)]
        t, = struct.unpack(">I", d[8 + 20 * n:])
        return {"image_id": img, "reference_image_id": ref, "validity": val,
                "features": feats, "time_us": t}
    raise ValueError(f"unexpected TM {service},{subtype}")


def parse_tms(hexes):
    ptypes = param_types()
    out = []
    for h in hexes:
        raw = bytes.fromhex(h)
        tm = PusTm.unpack(raw, timestamp_len=7)  # raises on a CRC error
        sec = tm.pus_tm_sec_header
        out.append({
            "apid": tm.apid, "seq_count": tm.seq_count, "service": tm.service,
            "subtype": tm.subservice, "counter": sec.message_counter, "dest": sec.dest_id,
            "time": cuc_seconds(tm.timestamp), "len": tm.packet_len,
            "fields": decode_source(tm.service, tm.subservice, tm.source_data, ptypes),
        })
    return out


def ccsdspy_220_1(hexes):
    """Decode the 220,1 packets again with ccsdspy's fixed-length decoder."""
    raws = [bytes.fromhex(h) for h in hexes]
    raws = [r for r in raws if r[7:9] == bytes([220, 1])]
    if not raws:
        return []
    fields = [PacketField(name=f"sec_hdr{i}", data_type="uint", bit_length=16) for i in range(7)]
    fields += [PacketField(name="image_id", data_type="uint", bit_length=16),
              PacketField(name="validity", data_type="uint", bit_length=16)]
    fields += [PacketField(name=n, data_type="float", bit_length=32)
               for n in ("cx", "cy", "radius", "coarse", "range", "peak")]
    fields += [PacketField(name="time_us", data_type="uint", bit_length=32)]
    fields += [PacketField(name=n, data_type="float", bit_length=32)
               for n in ("sigma_x", "sigma_y", "sigma_range", "limb_rms", "limb_coverage")]
    fields += [PacketField(name="crc", data_type="uint", bit_length=16)]
    res = ccsdspy.FixedLength(fields).load(io.BytesIO(b"".join(raws)))
    floats = ("cx", "cy", "radius", "coarse", "range", "peak", "sigma_x", "sigma_y",
              "sigma_range", "limb_rms", "limb_coverage")
    names = ("image_id", "validity", "time_us") + floats

    def value(n, i):
        if n not in floats:
            return int(res[n][i])
        v = float(res[n][i])
        return None if math.isnan(v) else v

    return [{n: value(n, i) for n in names} for i in range(len(raws))]


def main():
    hexes = json.loads(Path(sys.argv[1]).read_text())
    json.dump({"tcs": build_tcs(), "tms": parse_tms(hexes), "ccsdspy_220_1": ccsdspy_220_1(hexes)},
              sys.stdout)


if __name__ == "__main__":
    main()

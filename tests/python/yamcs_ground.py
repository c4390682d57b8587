"""A ground operator on Yamcs (through yamcs-client, Yamcs' HTTP API), for
tools/ipu/tests/yamcs.rs.

  yamcs_ground.py drive HTTP_PORT RECORD_FILE IMAGE_ID
      waits for Yamcs and its link to the IPU, then commands from Yamcs: 17,1, 20,1 (all
      parameters), 3,27, the image record of RECORD_FILE uploaded in 13,9 / 13,10 / 13,11 parts as
      image IMAGE_ID, and 8,1 process image (CLAMB, sun along +x); prints each command's
      verification and the decoded values of 3,25, 20,2 and 220,1.
  yamcs_ground.py clamb HTTP_PORT IMAGE_ID
      waits until the 220,1 of image IMAGE_ID reaches Yamcs (sent by another client, seen
      through the ground tap) and prints its decoded values, live ("realtime") and as Yamcs'
      parameter archive holds them ("archive").

Prints one JSON object. Every wait is bounded. Exit code 3: yamcs-client is missing.
"""

import json
import sys
import time

try:
    from yamcs.client import YamcsClient
except ImportError as exc:  # pragma: no cover - reported to the Rust side
    print(f"MISSING_MODULE: {exc}", file=sys.stderr)
    sys.exit(3)

INSTANCE = "ipu"
PART = 8000
WAIT_S = 60.0

CLAMB = ["image_id", "validity", "centre_x", "centre_y", "radius", "coarse_radius",
         "apparent_range", "peak_correlation", "processing_time"]
HK = ["mode", "active_link", "images_stored", "tcs_accepted", "tcs_rejected", "requests_done",
      "requests_failed", "uptime_s"]
PARAMETERS = ["bright_pixel_threshold", "radius_factor_min", "radius_factor_count",
              "morphological_opening", "didymos_diameter", "deadline"]


def until(what, probe, wait_s=WAIT_S):
    """The first truthy result of probe(), polled until wait_s; exits with a message if none."""
    deadline = time.monotonic() + wait_s
    last = None
    while time.monotonic() < deadline:
        try:
            result = probe()
            if result:
                return result
        except Exception as exc:  # Yamcs still starting: connection refused, 503, ...
            last = exc
        time.sleep(0.25)
    sys.exit(f"timed out after {wait_s} s waiting for {what} (last error: {last})")


def connect(port):
    client = YamcsClient(f"127.0.0.1:{port}")
    until("the Yamcs HTTP API", lambda: client.get_server_info())
    until("the link to the IPU",
          lambda: client.get_link(INSTANCE, "ipu").get_info().status == "OK")
    return client, client.get_processor(INSTANCE, "realtime")


def value(processor, name):
    v = processor.get_parameter_value(f"/IPU/{name}", from_cache=True)
    if v is None:
        return None
    eng = v.eng_value
    return eng if isinstance(eng, (int, float, bool, str)) or eng is None else str(eng)


def values(processor, system, names):
    return {n: value(processor, f"{system}/{n}") for n in names}


def run(connection, name, args=None):
    """Issues /IPU/name and waits for its completion; returns its verifier statuses."""
    command = connection.issue(f"/IPU/{name}", args or {})
    command.await_complete(timeout=WAIT_S)
    attributes = command.attributes
    return {
        "success": command.is_success(),
        "error": command.error,
        "verifiers": {k[len("Verifier_"):-len("_Status")]: v for k, v in attributes.items()
                      if k.startswith("Verifier_") and k.endswith("_Status")},
    }


def drive(port, record_file, image_id):
    client, processor = connect(port)
    connection = processor.create_command_connection()
    result = {"commands": {}}
    result["commands"]["are_you_alive"] = run(connection, "are_you_alive")
    result["commands"]["report_parameter_all"] = run(connection, "report_parameter_all")
    result["parameters"] = until("the 20,2 values", lambda: (
        lambda v: v if None not in v.values() else None)(
        values(processor, "parameter_value_report", PARAMETERS)))
    result["commands"]["one_shot_housekeeping"] = run(connection, "one_shot_housekeeping")
    result["housekeeping"] = until("the 3,25 values", lambda: (
        lambda v: v if None not in v.values() else None)(
        values(processor, "housekeeping_report/ipu_status", HK)))

    with open(record_file, "rb") as f:
        record = f.read()
    parts = [record[i:i + PART] for i in range(0, len(record), PART)]
    upload = []
    for n, part in enumerate(parts, start=1):
        kind = "first" if n == 1 else ("last" if n == len(parts) else "intermediate")
        upload.append(run(connection, f"large_uplink_{kind}_part", {
            "transaction_id": image_id, "part_sequence_number": n, "part": part}))
    result["upload"] = upload
    result["commands"]["process_image"] = run(connection, "process_image", {
        "image_id": image_id, "algorithm": "CLAMB", "target": "Didymos",
        "sun_x": 1.0, "sun_y": 0.0, "sun_z": 0.0, "reference_image_id": 0})
    result["clamb"] = clamb_of(processor, image_id)
    print(json.dumps(result))


def clamb_of(processor, image_id):
    return until(f"the 220,1 of image {image_id}", lambda: (
        lambda v: v if v["image_id"] == image_id else None)(
        values(processor, "clamb_report", CLAMB)))


def archived(client, processor, image_id):
    """The 220,1 fields in the parameter archive at the generation time of the live 220,1."""
    at = processor.get_parameter_value("/IPU/clamb_report/image_id", from_cache=True)
    archive = client.get_archive(INSTANCE)

    def probe():
        record = {}
        for name in CLAMB:
            found = [v for v in archive.list_parameter_values(f"/IPU/clamb_report/{name}")
                     if v.generation_time == at.generation_time]
            if not found:
                return None
            record[name] = found[0].eng_value
        return record if record["image_id"] == image_id else None

    return until(f"the 220,1 of image {image_id} in the parameter archive", probe)


def main():
    mode, port = sys.argv[1], int(sys.argv[2])
    if mode == "drive":
        drive(port, sys.argv[3], int(sys.argv[4]))
    elif mode == "clamb":
        client, processor = connect(port)
        image_id = int(sys.argv[3])
        realtime = clamb_of(processor, image_id)
        print(json.dumps({"realtime": realtime, "archive": archived(client, processor, image_id)}))
    else:
        sys.exit(f"unknown mode {mode}")


if __name__ == "__main__":
    main()

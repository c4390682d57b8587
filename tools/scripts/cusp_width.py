#!/usr/bin/env python3
"""How well the cusps of the lit region measure a body's centre and size (CLAMB analysis).

For an ellipsoid the limb and the terminator are central sections, so the two cusps are
symmetric about the centre: the midpoint of the lit region's extremes across the sun direction
is the centre's across-sun coordinate (CLAMB's improved chain uses that), and their half
distance is a size measure that the along-sun roughness of the sub-solar limb does not touch.
This script measures both against the truth on a scene folder:

    ipu scene --scenario flyby --format pgm --out /tmp/flyby-pgm
    python3 tools/scripts/cusp_width.py /tmp/flyby-pgm [THRESHOLD_DN]

It prints the across-sun error of the cusp midpoint, and the ratio of the cusp half-width to
the true radius (mean and spread). The ratio is the body's half-extent along the across-sun axis
over its mean radius: for a spinning oblate body it depends on where the spin pole points, not
on the rotation phase, so a small spread says the width would give the radius (and so the range)
more precisely than the sub-solar limb, whose reach changes as the body turns, provided the
pole direction is known. Needs numpy. Only the main body's pixels count: those within 1.3 true
radii of its centre.
"""
import json
import math
import sys
from pathlib import Path

import numpy as np

QUANTILE = 0.2  # per cent of the lit pixels taken as each cusp's tail, as in clamb-core


def read_pgm(path):
    data = path.read_bytes()
    fields = data.split(maxsplit=3)  # magic, width, height; the rest starts with maxval
    width, height = int(fields[1]), int(fields[2])
    maxval = int(fields[3].split(maxsplit=1)[0])
    n = width * height * (1 if maxval < 256 else 2)
    dtype = np.uint8 if maxval < 256 else ">u2"
    return np.frombuffer(data[-n:], dtype=dtype).reshape(height, width).astype(float)


def main():
    folder = Path(sys.argv[1])
    threshold = float(sys.argv[2]) if len(sys.argv) > 2 else 20.0
    across_errors, width_ratios = [], []
    for line in (folder / "truth.jsonl").read_text().splitlines():
        truth = json.loads(line)
        body = truth["didymos"]
        image = read_pgm(folder / Path(truth["image"]).with_suffix(".pgm").name)
        cx, cy = body["centre_px"]
        radius = body["radius_px"]
        ys, xs = np.nonzero(image > threshold)
        keep = np.hypot(xs - cx, ys - cy) < 1.3 * radius
        xs, ys = xs[keep], ys[keep]
        if len(xs) < 20:
            continue
        azimuth = math.radians(truth["sun_image_azimuth_deg"])
        ux, uy = math.cos(azimuth), math.sin(azimuth)
        across = -xs * uy + ys * ux
        low, high = np.percentile(across, [QUANTILE, 100.0 - QUANTILE])
        across_errors.append(0.5 * (low + high) - (-cx * uy + cy * ux))
        width_ratios.append(0.5 * (high - low) / radius)
    across_errors, width_ratios = np.array(across_errors), np.array(width_ratios)
    print(f"{len(across_errors)} frames, threshold {threshold} DN")
    print(f"cusp midpoint across the sun: mean |error| {np.mean(np.abs(across_errors)):.2f} px, "
          f"bias {np.mean(across_errors):+.2f} px")
    print(f"cusp half-width / true radius: mean {np.mean(width_ratios):.3f}, "
          f"std {np.std(width_ratios):.3f} ({100 * np.std(width_ratios) / np.mean(width_ratios):.1f} %)")


if __name__ == "__main__":
    main()

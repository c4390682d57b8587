#!/usr/bin/env python3
"""OpenCV side of the KLT comparison (algorithm notes, section 5).

Reads the pairs written by `cargo run --release -p clamb-core --example klt_pairs -- DIR`
and tracks them with OpenCV: goodFeaturesToTrack(300, 0.01, 10) then calcOpticalFlowPyrLK
(21 x 21, 3 levels, 30 iterations / eps 0.01), with and without a 0.5 px forward-backward check.
Usage: python3 tools/scripts/klt_opencv.py DIR    (needs opencv-python-headless, numpy)
"""
import csv
import sys
import time
from pathlib import Path

import cv2
import numpy as np

cv2.setNumThreads(1)  # one core, as the IP-SW and our tracker run
LK = dict(winSize=(21, 21), maxLevel=3,
          criteria=(cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 30, 0.01))


def track(ref, cur):
    p0 = cv2.goodFeaturesToTrack(ref, 300, 0.01, 10)
    p1, st, _ = cv2.calcOpticalFlowPyrLK(ref, cur, p0, None, **LK)
    return p0, p1, st


def stats(err):
    err = np.sort(err)
    return err.mean(), np.median(err), err[int(round((len(err) - 1) * 0.95))]


def main():
    root = Path(sys.argv[1] if len(sys.argv) > 1 else "klt_pairs")
    print(f"OpenCV {cv2.__version__}: goodFeaturesToTrack(300, 0.01, 10) + calcOpticalFlowPyrLK(21, 3, 30/0.01)")
    with open(root / "truth.csv") as f:
        for row in csv.DictReader(f):
            ref = cv2.imread(str(root / row["reference"]), cv2.IMREAD_GRAYSCALE)
            cur = cv2.imread(str(root / row["current"]), cv2.IMREAD_GRAYSCALE)
            shift = np.array([float(row["shift_x"]), float(row["shift_y"])])
            best = float("inf")
            for _ in range(5):
                t = time.perf_counter()
                track(ref, cur)
                best = min(best, (time.perf_counter() - t) * 1e3)
            p0, p1, st = track(ref, cur)
            ok = st.ravel() == 1
            d = (p1 - p0).reshape(-1, 2)
            err = np.linalg.norm(d - shift, axis=1)
            back, st_b, _ = cv2.calcOpticalFlowPyrLK(cur, ref, p1, None, **LK)
            fb = np.linalg.norm((back - p0).reshape(-1, 2), axis=1)
            keep = ok & (st_b.ravel() == 1) & (fb <= 0.5)
            m, med, p95 = stats(err[ok])
            mf, medf, p95f = stats(err[keep])
            print(f"shift ({shift[0]:5.2f}, {shift[1]:5.2f}) noise {row['noise']}: "
                  f"{ok.sum():3d} of {len(p0)} tracked, mean {m:.4f} median {med:.4f} p95 {p95:.4f} px; "
                  f"with FB 0.5: {keep.sum():3d} kept, mean {mf:.4f} median {medf:.4f} p95 {p95f:.4f}; "
                  f"best of 5 {best:.1f} ms")


if __name__ == "__main__":
    main()

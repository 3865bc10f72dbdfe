#!/usr/bin/python3
"""Leave-one-light-out re-render error of `spax fit-images` on real dome captures without
ground truth: each image in turn is left out of the fit and predicted by it (`--hold-out K`).

usage: bench/dome_holdout.py SPAX DIRS.txt MODEL LIST.txt MASK.png [LIST.txt MASK.png]...

Prints per capture the mean over the held-out images of the relative error's RMS and median,
|predicted − measured| / (measured + 0.01), for MODEL and for photometric stereo's Lambertian
surface fitted to the same images, and their ratio (below 1: the model predicts unseen light
better than Lambert does).
"""
import re
import subprocess
import sys
import tempfile

import numpy as np

LINE = re.compile(r"RMS ([0-9.e+-]+), median ([0-9.e+-]+); photometric stereo's Lambertian RMS ([0-9.e+-]+), median ([0-9.e+-]+)")


def main():
    if len(sys.argv) < 6 or len(sys.argv) % 2:
        sys.exit(__doc__)
    spax, dirs, model = sys.argv[1:4]
    print(f"{'capture':24s} {'model RMS':>10s} {'Lambert RMS':>12s} {'ratio':>6s} {'model med':>10s} {'Lambert med':>12s} {'ratio':>6s}")
    for lst, mask in zip(sys.argv[4::2], sys.argv[5::2]):
        count = sum(1 for l in open(lst) if l.split("#")[0].strip())
        rows = []
        with tempfile.TemporaryDirectory() as d:
            for k in range(1, count + 1):
                out = subprocess.run([spax, "fit-images", "--images", lst, "--lights", dirs, "--mask", mask, "--model", model, "--hold-out", str(k),
                                      "--quiet", "-o", f"{d}/m.spax"], check=True, capture_output=True, text=True).stdout
                rows.append([float(v) for v in LINE.search(out).groups()])
        r = np.array(rows).mean(0)
        name = lst.rsplit("/", 1)[-1]
        print(f"{name:24s} {r[0]:10.4f} {r[2]:12.4f} {r[0] / r[2]:6.3f} {r[1]:10.4f} {r[3]:12.4f} {r[1] / r[3]:6.3f}", flush=True)


if __name__ == "__main__":
    main()

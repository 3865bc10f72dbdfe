#!/usr/bin/python3
"""Normals of a real sphere against its known shape: `spax fit-images --normals-out` for each
model, its photometric-stereo start, and the plain least-squares baseline (every light, no
outliers left out: Woodham 1980), as mean and median angular error in degrees.

usage: bench/sphere_normals.py SPAX LIST.txt DIRS.txt SPHERE_MASK.png [MODEL...]

The truth is the sphere whose silhouette is the circle fitted to the mask's edge, inside 95 % of
its radius (the rim, where the mask and the fitted circle disagree by a pixel, is left out).
MODELs default to lambert and ward-gm.
"""
import os
import subprocess
import sys
import tempfile

import numpy as np
import OpenImageIO as oiio

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lights_vs_matte import angle, grey, listed, rows, sphere_normals  # noqa: E402


def channels(path, names):
    b = oiio.ImageBuf(path)
    have = list(b.spec().channelnames)
    px = b.get_pixels(oiio.FLOAT)
    return np.stack([px[:, :, have.index(n)] for n in names], -1)


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    spax, lst, dirs, mask = sys.argv[1:5]
    models = sys.argv[5:] or ["lambert", "ward-gm"]
    truth, inside = sphere_normals(grey(mask))
    L = rows(dirs)
    L /= np.linalg.norm(L, axis=1, keepdims=True)
    stack = np.array([grey(f)[inside] for f in listed(lst)])
    g = np.linalg.lstsq(L, stack, rcond=None)[0].T
    ls = g / np.linalg.norm(g, axis=1, keepdims=True)
    out = [("least squares, all lights", angle(ls, truth[inside]))]
    with tempfile.TemporaryDirectory() as d:
        for m in models:
            n_exr = os.path.join(d, m + ".exr")
            subprocess.run([spax, "fit-images", "--images", lst, "--lights", dirs, "--mask", mask, "--model", m, "--quiet",
                            "-o", os.path.join(d, m + ".spax"), "--normals-out", n_exr], check=True)
            if m == models[0]:
                ps = channels(n_exr, ["ps_normal.x", "ps_normal.y", "ps_normal.z"])[inside]
                out.append(("photometric stereo (the fit's start)", angle(ps, truth[inside])))
            n = channels(n_exr, ["normal.x", "normal.y", "normal.z"])[inside]
            out.append((f"--normals-out, --model {m}", angle(n, truth[inside])))
    print(f"{'normals':40s}  mean°  median°  p95°   ({inside.sum()} pixels)")
    for name, a in out:
        print(f"{name:40s} {a.mean():6.2f} {np.median(a):7.2f} {np.percentile(a, 95):6.2f}")


if __name__ == "__main__":
    main()

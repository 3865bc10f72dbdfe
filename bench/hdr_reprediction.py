#!/usr/bin/python3
"""HDR merge of real brackets, spax against OpenCV 4.6, scored by how well each merge
re-predicts its own inputs.

usage: bench/hdr_reprediction.py SPAX LIST.txt [LIST.txt ...] [--response debevec|robertson]

LIST.txt: one image per line, `FILE TIME [...]` (TIME the exposure in any unit; `#` lines are
comments; files relative to the list), as the brackets of SSARCandy/HDR-imaging give them.

The score: for every input pixel whose value is 5..250, its value predicted from the merged
radiance E times that image's exposure time t through the method's own recovered curve,
ẑ = argmin_z |g(z) − ln(E t)|, and the RMS of z − ẑ in grey levels over all images and
channels. The baseline is OpenCV's createCalibrateDebevec + createMergeDebevec with their
defaults. Both methods get the images in the list's order. Prints one row per bracket.
"""
import os
import subprocess
import sys
import tempfile
import time

import cv2
import numpy as np
import OpenImageIO as oiio


def read_list(path):
    folder = os.path.dirname(path)
    files, times = [], []
    for line in open(path):
        parts = line.split()
        if not parts or parts[0].startswith("#"):
            continue
        files.append(os.path.join(folder, parts[0]))
        times.append(float(parts[1]))
    return files, np.array(times)


def inverse_lookup(g, ln_x):
    """argmin_z |g(z) − ln x| for every ln x, any curve (monotone or not), through a fine table."""
    lo, hi = g.min() - 1, g.max() + 1
    grid = np.linspace(lo, hi, 65536)
    table = np.abs(g[None, :] - grid[:, None]).argmin(axis=1)
    idx = np.clip(np.round((ln_x - lo) / (hi - lo) * 65535), 0, 65535).astype(np.int64)
    return table[idx]


def reprediction_rms(images, times, radiance, g):
    """images: list of (H, W, C) uint8; radiance (H, W, C); g (256, C) ln exposure per value."""
    sq, n = 0.0, 0
    for img, t in zip(images, times):
        for c in range(img.shape[2]):
            z = img[..., c].astype(np.int64)
            used = (z >= 5) & (z <= 250)
            e = radiance[..., c][used].astype(np.float64)
            ln_x = np.where(e > 0, np.log(np.maximum(e, 1e-300) * t), -np.inf)
            pred = np.where(np.isfinite(ln_x), inverse_lookup(g[:, c], np.where(np.isfinite(ln_x), ln_x, 0)), g[:, c].argmin())
            sq += float(((z[used] - pred) ** 2).sum())
            n += int(used.sum())
    return np.sqrt(sq / n)


def monotone(g):
    return bool((np.diff(g, axis=0) >= 0).all())


def opencv(images, times):
    t0 = time.perf_counter()
    crf = cv2.createCalibrateDebevec().process(images, times.astype(np.float32))
    hdr = cv2.createMergeDebevec().process(images, times.astype(np.float32), crf)
    seconds = time.perf_counter() - t0
    g = np.log(np.maximum(crf.reshape(256, -1).astype(np.float64), 1e-300))
    return hdr, g, seconds


def spax(binary, files, times, response, work):
    out, curve = os.path.join(work, "m.exr"), os.path.join(work, "curve.csv")
    t0 = time.perf_counter()
    subprocess.run([binary, "hdr", "merge", *files, "--exposure-times", *[repr(float(t)) for t in times], "--response", response,
                    "--response-out", curve, "-o", out], check=True, stdout=subprocess.DEVNULL)
    seconds = time.perf_counter() - t0
    hdr = oiio.ImageBuf(out).get_pixels(oiio.FLOAT)
    g = np.loadtxt(curve, delimiter=",", skiprows=1)[:, 1:]
    return hdr, g, seconds


def main():
    args = sys.argv[1:]
    response = "debevec"
    if "--response" in args:
        i = args.index("--response")
        response = args[i + 1]
        del args[i:i + 2]
    binary, lists = args[0], args[1:]
    print(f"{'bracket':<28} {'images':>6} {'spax ' + response:>16} {'OpenCV 4.6':>11} {'ratio':>6}  monotone spax/OpenCV   seconds spax/OpenCV")
    for path in lists:
        files, times = read_list(path)
        images = [oiio.ImageBuf(f).get_pixels(oiio.UINT8) for f in files]
        with tempfile.TemporaryDirectory() as work:
            s_hdr, s_g, s_sec = spax(binary, files, times, response, work)
        c_hdr, c_g, c_sec = opencv(images, times)
        s, c = reprediction_rms(images, times, s_hdr, s_g), reprediction_rms(images, times, c_hdr, c_g)
        name = os.path.basename(os.path.dirname(os.path.abspath(path)))
        print(f"{name:<28} {len(files):>6} {s:>16.2f} {c:>11.2f} {s / c:>6.3f}  {str(monotone(s_g)):>8}/{str(monotone(c_g)):<8} {s_sec:>9.2f}/{c_sec:.2f}")


if __name__ == "__main__":
    main()

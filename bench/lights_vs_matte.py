#!/usr/bin/python3
"""The light directions `spax lights` finds on a mirror sphere against those the same lights give
on matte objects of the same set, through photometric stereo.

usage: bench/lights_vs_matte.py SPAX DIRS.txt MATTE_SPHERE_LIST.txt MATTE_SPHERE_MASK.png [OBJECT_LIST.txt OBJECT_MASK.png]...

DIRS.txt is spax lights' output. On the matte sphere the normals are known from its silhouette
(the circle fitted to its mask), so each light's direction is the least-squares b in
value = b · n over the pixels it lights (shadows, the sphere's highlight and clipped pixels left
out in three trimmed rounds). On an object the normals are not known: they come from photometric
stereo under DIRS.txt, and each light is then re-estimated from them the same way; the angle it
moves says how far the images disagree with the mirror sphere's lights. Prints one row per light
and the mean and largest angles, in degrees.
"""
import sys

import numpy as np
import OpenImageIO as oiio


def grey(path):
    px = oiio.ImageBuf(path).get_pixels(oiio.FLOAT)
    return px.mean(2) if px.ndim == 3 else px


def listed(list_path):
    import os
    base = os.path.dirname(list_path)
    out = []
    for line in open(list_path):
        line = line.split("#")[0].strip()
        if line:
            out.append(line if os.path.isabs(line) else os.path.join(base, line))
    return out


def rows(path):
    return np.array([[float(v) for v in l.split("#")[0].split()] for l in open(path) if l.split("#")[0].strip()])


def sphere_normals(mask):
    """Normals of the sphere whose silhouette is the mask (algebraic circle fit to its edge)."""
    m = mask > 0.5 * mask.max()
    edge = m & ~(np.roll(m, 1, 0) & np.roll(m, -1, 0) & np.roll(m, 1, 1) & np.roll(m, -1, 1))
    ys, xs = np.nonzero(edge)
    xs, ys = xs + 0.5, ys + 0.5
    a = np.stack([xs, ys, np.ones_like(xs)], 1)
    d, e, f = np.linalg.lstsq(a, -(xs ** 2 + ys ** 2), rcond=None)[0]
    cx, cy = -d / 2, -e / 2
    r = np.sqrt(cx * cx + cy * cy - f)
    h, w = mask.shape
    yy, xx = np.mgrid[0:h, 0:w] + 0.5
    nx, ny = (xx - cx) / r, -(yy - cy) / r
    inside = nx * nx + ny * ny < 0.95 ** 2  # a rim of 2.5 % left out
    nz = np.sqrt(np.clip(1 - nx * nx - ny * ny, 0, 1))
    return np.stack([nx, ny, nz], -1), inside


def light_from(values, normals, clip):
    """b with value ≈ b · n where lit, trimmed of shadows, highlights and clipped pixels."""
    use = (values > 0.02) & (values < clip)
    b = np.zeros(3)
    for _ in range(4):
        b = np.linalg.lstsq(normals[use], values[use], rcond=None)[0]
        pred = normals @ b
        res = values - pred
        s = 1.4826 * np.median(np.abs(res[use]))
        use = (pred > 0.1 * np.linalg.norm(b)) & (np.abs(res) < 2.5 * s) & (values < clip)
    return b / np.linalg.norm(b)


def photometric_stereo(stack, L, clip):
    """Per pixel Lambertian normal, the darkest and brightest reading of each pixel left out."""
    n_img, n_px = stack.shape
    order = np.argsort(stack, 0)
    keep = np.ones_like(stack, bool)
    np.put_along_axis(keep, order[:2], False, 0)
    np.put_along_axis(keep, order[-1:], False, 0)
    keep &= stack < clip
    N = np.zeros((n_px, 3))
    for p in range(n_px):
        k = keep[:, p]
        if k.sum() >= 3:
            g = np.linalg.lstsq(L[k], stack[k, p], rcond=None)[0]
            N[p] = g / max(np.linalg.norm(g), 1e-12)
    return N


def angle(a, b):
    return np.degrees(np.arccos(np.clip(np.sum(a * b, -1), -1, 1)))


def main():
    if len(sys.argv) < 5 or len(sys.argv) % 2 == 0:
        sys.exit(__doc__)
    dirs = rows(sys.argv[2])
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    clip = 254.5 / 255
    files = listed(sys.argv[3])
    normals, inside = sphere_normals(grey(sys.argv[4]))
    stack = np.array([grey(f)[inside] for f in files])
    matte = np.array([light_from(v, normals[inside], clip) for v in stack])
    results = [("matte sphere (normals from its silhouette)", angle(matte, dirs))]
    for lst, mask in zip(sys.argv[5::2], sys.argv[6::2]):
        m = grey(mask) > 0.5
        stack = np.array([grey(f)[m] for f in listed(lst)])
        N = photometric_stereo(stack, dirs, clip)
        ok = np.linalg.norm(N, axis=1) > 0.5
        again = np.array([light_from(v[ok], N[ok], clip) for v in stack])
        results.append((lst, angle(again, dirs)))
    print("light " + " ".join(f"{k:5d}" for k in range(len(dirs))) + "   mean    max")
    for name, a in results:
        print(f"{name}\n      " + " ".join(f"{v:5.2f}" for v in a) + f"  {a.mean():5.2f}  {a.max():5.2f}")


if __name__ == "__main__":
    main()

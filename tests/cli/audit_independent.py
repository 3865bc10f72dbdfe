#!/usr/bin/python3
"""Naive sRGB relighting error of a chart, computed from the CIE tables with numpy alone
(an implementation independent of spax's C++), compared with a spax audit.json.

usage: audit_independent.py DATA_DIR SPECTRA.csv AUDIT.json ILLUMINANT...
"""
import csv, json, math, sys
import numpy as np

def read_table(path):
    rows = [r for r in csv.reader(l for l in open(path) if not l.startswith('#'))]
    head, body = rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
    return head[1:], body[:, 0], body[:, 1:]

def column(path, name):
    names, wl, values = read_table(path)
    return wl, values[:, names.index(name)]

def illuminant(data, name):
    files = {'A': 'cie_illuminant_A_5nm.csv', 'D65': 'cie_illuminant_D65_5nm.csv'}
    if name in files: return column(f'{data}/{files[name]}', name)
    if name[0] == 'F' and name[1].isdigit(): name = 'FL' + name[1:]  # F4 is FL4
    if name.startswith('FL3.'): return column(f'{data}/cie_illuminants_FL3.1-FL3.15_5nm.csv', name)
    if name.startswith('FL'): return column(f'{data}/cie_illuminants_F1-F12_5nm.csv', name)
    if name.startswith('HP'): return column(f'{data}/cie_illuminants_HP1-HP5_5nm.csv', name)
    if name.startswith('LED'): return column(f'{data}/cie_illuminants_LED_5nm.csv', name)
    raise SystemExit('unknown illuminant ' + name)

def ciede2000(l1, l2):
    L1, a1, b1 = l1; L2, a2, b2 = l2
    C1, C2 = math.hypot(a1, b1), math.hypot(a2, b2)
    Cb = (C1 + C2) / 2
    G = 0.5 * (1 - math.sqrt(Cb**7 / (Cb**7 + 25**7)))
    a1p, a2p = (1 + G) * a1, (1 + G) * a2
    C1p, C2p = math.hypot(a1p, b1), math.hypot(a2p, b2)
    h1p = math.degrees(math.atan2(b1, a1p)) % 360 if C1p else 0
    h2p = math.degrees(math.atan2(b2, a2p)) % 360 if C2p else 0
    dL, dC = L2 - L1, C2p - C1p
    dh = 0 if C1p * C2p == 0 else (h2p - h1p + 180) % 360 - 180
    dH = 2 * math.sqrt(C1p * C2p) * math.sin(math.radians(dh) / 2)
    Lb, Cbp = (L1 + L2) / 2, (C1p + C2p) / 2
    if C1p * C2p == 0: hb = h1p + h2p
    elif abs(h1p - h2p) <= 180: hb = (h1p + h2p) / 2
    else: hb = (h1p + h2p + 360) / 2 if h1p + h2p < 360 else (h1p + h2p - 360) / 2
    T = 1 - 0.17*math.cos(math.radians(hb-30)) + 0.24*math.cos(math.radians(2*hb)) + 0.32*math.cos(math.radians(3*hb+6)) - 0.20*math.cos(math.radians(4*hb-63))
    dt = 30 * math.exp(-((hb - 275) / 25)**2)
    RC = 2 * math.sqrt(Cbp**7 / (Cbp**7 + 25**7))
    SL = 1 + 0.015 * (Lb - 50)**2 / math.sqrt(20 + (Lb - 50)**2)
    SC, SH = 1 + 0.045 * Cbp, 1 + 0.015 * Cbp * T
    RT = -math.sin(math.radians(2 * dt)) * RC
    return math.sqrt((dL/SL)**2 + (dC/SC)**2 + (dH/SH)**2 + RT*(dC/SC)*(dH/SH))

def lab(xyz, white):
    f = lambda t: np.where(t > (6/29)**3, np.cbrt(t), t / (3 * (6/29)**2) + 4/29)
    fx, fy, fz = f(xyz / white)
    return np.array([116*fy - 16, 500*(fx - fy), 200*(fy - fz)])

data, spectra_path, audit_path, names = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
grid = np.arange(380, 781, 5.0)
cmf_names, cmf_wl, cmf = read_table(f'{data}/cie1931_2deg_xyz_cmf_1nm.csv')
cmf = np.stack([np.interp(grid, cmf_wl, cmf[:, i]) for i in range(3)])
patch_names, wl, refl = read_table(spectra_path)
refl = np.stack([np.interp(grid, wl, refl[:, i]) for i in range(refl.shape[1])])  # ends held, as CIE 015 advises

def xyz_weights(spd):  # 3 × bands, perfect white at Y = 1
    w = spd * cmf
    return w / w[1].sum()

xy = np.array([[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]]); wxy = np.array([0.3127, 0.3290])
P = np.stack([[x / y, 1, (1 - x - y) / y] for x, y in xy]).T
S = np.linalg.solve(P, np.array([wxy[0] / wxy[1], 1, (1 - wxy.sum()) / wxy[1]]))
to_xyz = P * S; from_xyz = np.linalg.inv(to_xyz)

w65 = xyz_weights(np.interp(grid, *illuminant(data, 'D65')))
rgb_white = from_xyz @ w65.sum(axis=1)
material_rgb = (from_xyz @ (w65 @ refl.T)) / rgb_white[:, None]  # perfect white at (1, 1, 1)

audit = json.load(open(audit_path))
by_name = {i['name']: i for i in audit['illuminants']}
worst = 0
for name in names:
    W = xyz_weights(np.interp(grid, *illuminant(data, name), left=0, right=0))
    white = W.sum(axis=1)
    light_rgb = from_xyz @ white
    spectral = W @ refl.T
    relit = to_xyz @ (material_rgb * light_rgb[:, None])
    des = [ciede2000(lab(spectral[:, k], white), lab(relit[:, k], white)) for k in range(refl.shape[0])]
    ours = {p['name']: p['deltaE00'] for p in by_name[name]['patches']}
    diff = max(abs(ours[n] - d) for n, d in zip(patch_names, des))
    worst = max(worst, diff)
    print(f'{name:8s} independent mean {np.mean(des):6.3f} max {np.max(des):6.3f} | spax mean {np.mean(list(ours.values())):6.3f} | max |diff| {diff:.2e}')
sys.exit(0 if worst < 1e-3 else 1)

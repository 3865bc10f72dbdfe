# %% [markdown]
# # How far off is RGB relighting under fluorescent light?
#
# A notebook-style script (cells marked `# %%`, so Jupyter, VS Code and Spyder run it cell by
# cell; `python3 audit_f_series.py [MATERIAL] [OUT.png]` runs it whole). It audits a material
# under the twelve CIE F-series fluorescent illuminants -- spectral relighting against an sRGB
# pipeline, as `spax audit` does -- and plots the CIEDE2000 per illuminant with matplotlib.
#
# MATERIAL is a .spax file (a scan's) or `builtin:tile` (default).

# %%
import sys

import matplotlib

matplotlib.use("Agg")  # files, no display needed
import matplotlib.pyplot as plt
import numpy as np

import spax

material = sys.argv[1] if len(sys.argv) > 1 else "builtin:tile"
out = sys.argv[2] if len(sys.argv) > 2 else "audit_f_series.png"
illuminants = [f"F{i}" for i in range(1, 13)] + ["D65"]  # D65 as the reference point

# %% The audit: one render per illuminant, spectral and sRGB, compared pixel by pixel.
options = dict(resolution=64) if material.startswith("builtin:") else {}
audit = spax.audit(material, illuminants=illuminants, size=(200, 200), **options)
rows = [(i["name"], i["deltaE00"]["mean"], i["deltaE00"]["p95"], i["deltaE00"]["max"]) for i in audit.report["illuminants"]]
print(f"{'illuminant':>10} {'mean':>6} {'p95':>6} {'max':>6}")
for name, mean, p95, peak in rows:
    print(f"{name:>10} {mean:6.2f} {p95:6.2f} {peak:6.2f}")

# %% The plot: mean and 95th percentile per illuminant, and the worst one's ΔE00 map.
names = [r[0] for r in rows]
worst = max(rows[:-1], key=lambda r: r[1])[0]
fig, (bars, image) = plt.subplots(1, 2, figsize=(11, 4), gridspec_kw={"width_ratios": [2, 1]})
x = np.arange(len(rows))
bars.bar(x - 0.2, [r[1] for r in rows], 0.4, label="mean")
bars.bar(x + 0.2, [r[2] for r in rows], 0.4, label="95th percentile")
bars.axhline(1.0, color="grey", lw=0.8, ls="--")
bars.set_xticks(x, names)
bars.set_ylabel("CIEDE2000, sRGB pipeline against spectral")
bars.set_title(f"{audit.report['material']}: RGB relighting error per illuminant")
bars.legend()
# Pixels outside the statistics (background, region borders) in grey, not as ΔE00 0.
de = np.ma.masked_where(audit.images[worst]["counted"] == 0, audit.images[worst]["delta_e"])
cmap = plt.get_cmap("magma").with_extremes(bad="0.6")
shown = image.imshow(de, cmap=cmap, vmin=0, vmax=max(1.0, float(np.percentile(de.compressed(), 99))))
image.set_title(f"ΔE00 under {worst}")
image.axis("off")
fig.colorbar(shown, ax=image, fraction=0.046)
fig.tight_layout()
fig.savefig(out, dpi=110)
print(f"{out}: worst {worst}")

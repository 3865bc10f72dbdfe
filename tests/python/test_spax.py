"""The Python module against the C++ command line and published values (run by scripts/test
through ctest, with PYTHONPATH at build/lib/python3/dist-packages and SPAX the spax binary)."""
import csv
import os
import pathlib
import subprocess
import sys

import numpy as np
import OpenImageIO as oiio
import pytest

import spax

SPAX = os.environ.get("SPAX", "spax")
HERE = pathlib.Path(__file__).parent


def cli(*args):
    return subprocess.run([SPAX, *map(str, args)], capture_output=True, text=True)


def exr(path):
    buf = oiio.ImageBuf(str(path))
    return buf.get_pixels(oiio.FLOAT), list(buf.spec().channelnames)


def test_sharma_ciede2000_pairs():
    rows = [r for r in csv.reader(l for l in open(HERE / "sharma2005_ciede2000.csv") if not l.startswith("#"))][1:]
    t = np.array(rows, float)
    lab1, lab2, expected = t[:, 0:3], t[:, 3:6], t[:, 6]
    np.testing.assert_allclose(spax.delta_e(lab1, lab2), expected, atol=5e-5)
    np.testing.assert_allclose(spax.delta_e(lab2, lab1, "2000"), expected, atol=5e-5)  # symmetric
    assert spax.delta_e(lab1, lab2).shape == (34,)
    # Broadcasting: one reference against all 34.
    assert spax.delta_e(lab1[0], lab2).shape == (34,)


def test_every_formula_on_the_colour_science_example():
    # colour-science's documented example (colour.difference), the values the C++ tests check too.
    a, b = [100.0, 21.57210357, 272.22819350], [100.0, 426.67945353, 72.39590835]
    assert spax.delta_e(a, b, "76") == pytest.approx(451.7133019, rel=1e-9)
    assert spax.delta_e(a, b, "94") == pytest.approx(83.7792255, rel=1e-9)
    assert spax.delta_e(a, b, "cmc") == pytest.approx(172.7047712, rel=1e-9)
    assert spax.delta_e(a, b, "2000") == pytest.approx(94.0356490, rel=1e-9)
    assert spax.delta_e_cmc(a, b, 1.0, 1.0) == spax.delta_e(a, b, "cmc11")
    with pytest.raises(spax.InputError, match="formula"):
        spax.delta_e(a, b, "95")


def test_lab_and_adaptation_identities_and_the_cli(tmp_path):
    # The perfect diffuser is L* 100, a* b* 0; von Kries-type transforms map white onto white.
    flat = spax.Spectrum("white", np.array([380.0, 780.0]), np.array([1.0, 1.0]))
    np.testing.assert_allclose(spax.lab(flat, "A"), [100, 0, 0], atol=1e-9)
    for method in spax.adaptation_methods():
        np.testing.assert_allclose(spax.adapt(spax.white("A"), "A", "D65", method), spax.white("D65"), rtol=1e-12)
    # A reflectance file: the module's L*a*b* is spax color lab's.
    w = np.arange(380.0, 781.0, 10.0)
    spectra = [spax.Spectrum("ramp", w, np.linspace(0.05, 0.9, w.size)), spax.Spectrum("bump", w, 0.2 + 0.6 * np.exp(-((w - 550) / 40) ** 2))]
    spax.write_spectra(tmp_path / "s.csv", spectra)
    back = spax.read_spectra(tmp_path / "s.csv")
    assert [s.name for s in back] == ["ramp", "bump"]
    np.testing.assert_allclose(back[1].values, spectra[1].values, rtol=1e-9)  # the file keeps 10 digits
    r = cli("color", "lab", "--illuminant", "D50", "--in", tmp_path / "s.csv", "--json")
    assert r.returncode == 0, r.stderr
    import json
    samples = json.loads(r.stdout)["samples"]
    np.testing.assert_allclose(spax.lab(back, "D50"), [s["Lab"] for s in samples], atol=1e-9)
    np.testing.assert_allclose(spax.xyz(back, "D50"), [s["XYZ"] for s in samples], atol=1e-9)


def test_spax_round_trip_through_numpy(tmp_path):
    m = spax.load_material("builtin:tile", resolution=24, seed=5)
    assert m.representation == "svbrdf-ward" and m.maps["kd"].shape == (24, 24, m.wavelengths.size)
    kd = m.maps["kd"]
    assert not kd.flags.owndata  # a view of the material's own memory, not a copy
    kd *= 0.5                    # edits the material in place
    np.testing.assert_array_equal(m.maps["kd"], kd)
    m.maps["alpha_x"][3, 4] = 0.21
    m.name = "halved"
    spax.write(m, tmp_path / "h.spax")
    back = spax.read(tmp_path / "h.spax")
    assert back.name == "halved"
    for name, a in m.maps.items():
        np.testing.assert_array_equal(back.maps[name], a, err_msg=name)
    np.testing.assert_array_equal(back.heights, m.heights)
    assert back.maps["alpha_x"][3, 4] == np.float32(0.21)
    assert not back.heights.flags.writeable
    # spax itself reads the file: its EXR maps (spax convert) hold the halved kd.
    assert cli("convert", tmp_path / "h.spax", tmp_path / "maps").returncode == 0
    original = spax.load_material("builtin:tile", resolution=24, seed=5)
    np.testing.assert_allclose(back.maps["kd"], 0.5 * original.maps["kd"], rtol=1e-7)


def test_render_equals_spax_render_exr(tmp_path):
    options = dict(illuminant="A", light="dir:30,40", view=(10, 20), size=(64, 48), spp=4, filter="bilinear")
    r = cli("render", "builtin:tile", "--resolution", 32, "--illuminant", "A", "--light", "dir:30,40", "--view", "10,20",
            "--size", "64x48", "--spp", 4, "--filter", "bilinear", "-o", tmp_path / "r.exr", "--quiet")
    assert r.returncode == 0, r.stderr
    pixels, channels = exr(tmp_path / "r.exr")
    assert channels == ["X", "Y", "Z", "A"]
    image = spax.render("builtin:tile", resolution=32, **options)
    assert image.shape == (48, 64, 4) and image.dtype == np.float32
    np.testing.assert_array_equal(image, pixels)
    # A Material object renders the same as its argument.
    np.testing.assert_array_equal(spax.render(spax.load_material("builtin:tile", resolution=32), **options), image)


def test_an_object_renders_as_spax_render_renders_it(tmp_path):
    r = cli("render", "builtin:vase", "--resolution", 64, "--illuminant", "F11", "--light", "dir:50,-60", "--assign", "rim=glaze-white",
            "--size", "48x40", "-o", tmp_path / "v.exr", "--quiet")
    assert r.returncode == 0, r.stderr
    pixels, channels = exr(tmp_path / "v.exr")
    image = spax.render("builtin:vase", "F11", light="dir:50,-60", resolution=64, assign="rim=glaze-white", size=(48, 40))
    assert image.shape == (40, 48, 3)
    np.testing.assert_array_equal(image, pixels)
    assert (image[..., 1] > 0).sum() > 300


def test_errors_carry_the_command_lines_message(tmp_path):
    r = cli("render", "builtin:tile", "--illuminant", "D65", "--spp", 0, "-o", tmp_path / "x.exr")
    assert r.returncode == 2
    message = r.stderr.strip().removeprefix("spax: error: ")
    with pytest.raises(spax.InputError) as e:
        spax.render("builtin:tile", "D65", spp=0)
    assert str(e.value) == message
    assert isinstance(e.value, ValueError)
    with pytest.raises(spax.InputError, match="unknown option '--sp'"):
        spax.render("builtin:tile", "D65", sp=4)
    with pytest.raises(spax.InputError, match="nothing.spax"):
        spax.read(tmp_path / "nothing.spax")
    (tmp_path / "bad.spax").write_bytes(b"SPAX\0\0\0\0not a material")
    with pytest.raises(spax.InputError, match="bad.spax"):
        spax.read(tmp_path / "bad.spax")
    assert not (tmp_path / "x.exr").exists()


def test_audit_dict_and_images():
    result = spax.audit("builtin:tile", resolution=32, illuminants=["A", "D65"], size=(96, 96), spp=1)
    assert [i["name"] for i in result.report["illuminants"]] == ["A", "D65"]
    a = result.images["A"]
    assert a["spectral"].shape == (96, 96, 3) and a["delta_e"].shape == (96, 96)
    counted = a["delta_e"][a["counted"] > 0]
    stats = result.report["illuminants"][0]["deltaE00"]
    assert counted.mean() == pytest.approx(stats["mean"], rel=1e-4)
    # Under D65 the sRGB pipeline is close; under A it is not.
    assert result.report["illuminants"][1]["deltaE00"]["mean"] < stats["mean"]


def test_scan_with_progress(tmp_path):
    spax.simulate(tmp_path / "cap", material="builtin:tile", material_resolution=32, resolution=48, turntable_steps=1,
                  white_leds=6, filtered_leds=1, filters=2, exposures=1)
    seen = []
    scan = spax.scan(tmp_path / "cap", tmp_path / "m.spax", pitch=2, threads=2, progress=lambda label, f: seen.append((label, f)))
    assert scan.material.representation == "svbrdf-ward"
    assert scan.report["texels"] == scan.material.width * scan.material.height > 0
    assert seen and all(0 <= f <= 1 for _, f in seen)
    assert {label for label, _ in seen} >= {"scan: fit"}
    with pytest.raises(spax.InputError, match="--model 'phong': use ward-gm"):
        spax.scan(tmp_path / "cap", tmp_path / "x.spax", model="phong")
    assert not (tmp_path / "x.spax").exists()


def test_the_f_series_notebook_example(tmp_path):
    example = HERE.parent.parent / "examples" / "python" / "audit_f_series.py"
    r = subprocess.run([sys.executable, str(example), "builtin:tile", str(tmp_path / "f.png")], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    table = {l.split()[0]: [float(v) for v in l.split()[1:]] for l in r.stdout.splitlines()[1:14]}
    assert sorted(table) == sorted([f"F{i}" for i in range(1, 13)] + ["D65"])
    assert table["D65"][0] < 0.01 < table["F4"][0]  # sRGB's own white: no error; a broad-band fluorescent: some
    png = oiio.ImageBuf(str(tmp_path / "f.png"))
    assert png.spec().width > 800 and png.spec().height > 300


def test_fit_images_of_a_lambertian_hemisphere(tmp_path):
    # A Lambertian hemisphere seen from above under 16 lights, as 16-bit PNGs; photometric-stereo
    # normals against the surface's own (as tests/cli/fit_images.sh, through Python).
    n, R = 48, 21.0
    yy, xx = np.mgrid[0:n, 0:n]
    x, y = (xx - 23.5) / R, (23.5 - yy) / R  # image row 0 at the top, y up
    inside = x * x + y * y < 0.8 ** 2
    N = np.stack([x, y, np.sqrt(np.clip(1 - x * x - y * y, 0, 1))], -1)
    k = np.arange(16) + 0.5
    th, ph = np.arccos(1 - k / 16 * (1 - np.cos(np.radians(60)))), np.pi * (3 - np.sqrt(5)) * k
    L = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], -1)
    names = []
    for i, l in enumerate(L):
        img = np.where(inside[..., None], np.array([0.5, 0.4, 0.3]) * np.clip(N @ l, 0, None)[..., None], 0.0)
        b = oiio.ImageBuf(oiio.ImageSpec(n, n, 3, oiio.UINT16))
        b.set_pixels(oiio.ROI(0, n, 0, n), np.round(img * 65535).astype(np.uint16))
        assert b.write(str(tmp_path / f"im{i:02d}.png"))
        names.append(f"im{i:02d}.png")
    (tmp_path / "list.txt").write_text("\n".join(names) + "\n")
    (tmp_path / "dirs.txt").write_text("\n".join(" ".join(f"{v:.9f}" for v in l) for l in L) + "\n")
    mask = oiio.ImageBuf(oiio.ImageSpec(n, n, 1, oiio.UINT8))
    mask.set_pixels(oiio.ROI(0, n, 0, n), np.ascontiguousarray((inside * 255).astype(np.uint8)[..., None]))
    assert mask.write(str(tmp_path / "mask.png"))
    seen = []
    m = spax.fit_images(tmp_path / "m.spax", tmp_path / "list.txt", tmp_path / "dirs.txt", mask=tmp_path / "mask.png", model="lambert",
                        progress=lambda label, f: seen.append(label))
    assert seen and m.width == n and m.height == n
    # The texel rows run up the image (texel row 0 at the image's bottom): flip to compare.
    err = np.degrees(np.arccos(np.clip((m.maps["normal"][::-1] * N).sum(-1), -1, 1)))[inside]
    assert np.median(err) < 0.5, np.median(err)


def test_fit_brdf_of_a_gonioreflectometer_file(tmp_path):
    data = HERE.parent / "data" / "gonio" / "krylon_blue.astm"
    fitted = spax.fit_brdf(data, tmp_path / "k.spax", model="blinn-phong")
    assert fitted.report["model"] == "blinn-phong" and fitted.report["points"] == 1439
    assert fitted.material.representation == "dichromatic-blinn-phong"
    assert fitted.material.maps["exponent"][0, 0] == pytest.approx(fitted.report["params"]["exponent"], rel=1e-6)
    with pytest.raises(spax.InputError, match="--model 'phong'"):
        spax.fit_brdf(data, tmp_path / "x.spax", model="phong")

"""spax: measured, multi-spectral material appearance, from Python.

The C++ library does the work (spax/_spax.*.so); this file gives it keyword arguments. Functions
that mirror a command (render, audit, scan, fit_images, simulate, run) take that command's
options as keywords -- ``spp=4`` is ``--spp 4``, ``fill_outliers=True`` is ``--fill-outliers`` --
and parse them with the command's own parser, so they accept exactly what the command line
accepts and raise :class:`InputError` (a ``ValueError``) with the message it prints.

Formulas and their sources are those of the C++ headers (docs/api.md lists them).
"""
from __future__ import annotations

import json
import os
import tempfile
from typing import Any, Callable, NamedTuple, Optional, Sequence, Union

import numpy as np

from . import _spax
from ._spax import (InputError, Material, adaptation_methods, delta_e_2000, delta_e_76, delta_e_94, delta_e_cmc,
                    illuminant_names, lab_to_xyz, read, write, xyz_to_lab)

__version__: str = _spax.__version__
#: The .spax container version this library writes, (major, minor).
format_version: tuple = _spax.format_version

Progress = Callable[[str, float], None]
"""A progress callback: ``progress(label, fraction)`` with fraction in [0, 1]."""
PathLike = Union[str, "os.PathLike[str]"]
MaterialLike = Union[Material, PathLike]


def _options(**options: Any) -> list:
    """Keyword arguments as command-line tokens: None and False are left out, True is a flag,
    sequences are joined by commas (size=(w, h) becomes WxH), output becomes -o."""
    tokens = []
    for key, value in options.items():
        if value is None or value is False:
            continue
        flag = "-o" if key == "output" else "--" + key.replace("_", "-")
        if value is True:
            tokens.append(flag)
            continue
        if key == "size" and not isinstance(value, str):
            value = f"{value[0]}x{value[1]}"
        elif isinstance(value, (list, tuple)):
            value = ",".join(str(v) for v in value)
        tokens += [flag, os.fspath(value) if isinstance(value, os.PathLike) else str(value)]
    return tokens


def _material(material: MaterialLike):
    return material if isinstance(material, Material) else os.fspath(material)


# --- spectra and colour ------------------------------------------------------------------------

class Spectrum(NamedTuple):
    """A spectrum as measured: values at increasing wavelengths (nm)."""
    name: str
    wavelengths: np.ndarray
    values: np.ndarray


def illuminant(name: PathLike) -> Spectrum:
    """A CIE illuminant by name (D65, A, F1-F12, FL3.1-15, HP1-5, LED-B1..., D<cct>), or an SPD file."""
    return Spectrum(*_spax.illuminant(os.fspath(name)))


def read_spectra(path: PathLike, emission: bool = False) -> list:
    """The spectra of a .csv or CGATS file (.sp .ti3 .cie .cgats ...), as a list of Spectrum."""
    names, wavelengths, values = _spax.read_spectra(os.fspath(path), emission)
    return [Spectrum(n, wavelengths, values[i]) for i, n in enumerate(names)]


def write_spectra(path: PathLike, spectra: Sequence[Spectrum], emission: bool = False) -> None:
    """Writes spectra sharing one wavelength column; the format follows the extension (.csv, else CGATS)."""
    if not spectra:
        raise InputError(f"{os.fspath(path)}: no spectra to write")
    wavelengths = np.asarray(spectra[0].wavelengths, float)
    for s in spectra:
        if not np.array_equal(np.asarray(s.wavelengths, float), wavelengths):
            raise InputError(f"{os.fspath(path)}: spectrum '{s.name}' is on other wavelengths than '{spectra[0].name}'")
    _spax.write_spectra(os.fspath(path), [s.name for s in spectra], wavelengths, np.array([s.values for s in spectra], float), emission)


def _reflectances(reflectance) -> tuple:
    if isinstance(reflectance, Spectrum):
        return np.asarray(reflectance.wavelengths, float), np.atleast_2d(np.asarray(reflectance.values, float)), True
    if isinstance(reflectance, (list, tuple)) and reflectance and isinstance(reflectance[0], Spectrum):
        wavelengths = np.asarray(reflectance[0].wavelengths, float)
        return wavelengths, np.array([s.values for s in reflectance], float), False
    wavelengths, values = reflectance
    values = np.asarray(values, float)
    return np.asarray(wavelengths, float), np.atleast_2d(values), values.ndim == 1


def xyz(reflectance, illuminant: str = "D65", observer: str = "1931", method: str = "auto", grid: str = "") -> np.ndarray:
    """CIE XYZ (Y = 100 for the perfect diffuser) of reflectances, as spax color lab computes it:
    data measured at 10 or 20 nm summed at their own wavelengths with ASTM E308's weights (derived
    as ASTM E2022 does; method "astm-e308", or "astm-e308-bandpass" for data not corrected for a
    triangular bandpass), other data interpolated to a grid ("START:END:STEP" nm, default
    380:780:5) and summed there as CIE 015 does ("cie015"); "auto" chooses. A reflectance is
    extended by its end values.

    reflectance: a Spectrum, a list of Spectrum on one grid, or (wavelengths, values) with values
    of shape (n,) or (count, n). Returns (3,) or (count, 3)."""
    wavelengths, values, single = _reflectances(reflectance)
    result, _, _ = _spax.reflectance_xyz(wavelengths, values, os.fspath(illuminant), observer, method, grid)
    return result[0] if single else result


def white(illuminant: str = "D65", observer: str = "1931", grid: str = "") -> np.ndarray:
    """XYZ of the perfect reflecting diffuser under the illuminant (Y = 100), CIE 015 on the grid."""
    return _spax.reflectance_xyz(np.array([300.0, 900.0]), np.ones((1, 2)), os.fspath(illuminant), observer, "cie015", grid)[1]


def lab(reflectance, illuminant: str = "D50", observer: str = "1931", method: str = "auto", grid: str = "") -> np.ndarray:
    """CIELAB of reflectances under the illuminant, relative to its perfect diffuser summed the same
    way (CIE 015:2004 §8.2.1; the method as in xyz)."""
    wavelengths, values, single = _reflectances(reflectance)
    result, white_xyz, _ = _spax.reflectance_xyz(wavelengths, values, os.fspath(illuminant), observer, method, grid)
    out = xyz_to_lab(result, white_xyz)
    return out[0] if single else out


_FORMULAS = {
    "76": lambda a, b: delta_e_76(a, b),
    "94": lambda a, b: delta_e_94(a, b),
    "94t": lambda a, b: delta_e_94(a, b, textiles=True),
    "cmc": lambda a, b: delta_e_cmc(a, b, 2.0, 1.0),
    "cmc11": lambda a, b: delta_e_cmc(a, b, 1.0, 1.0),
    "2000": lambda a, b: delta_e_2000(a, b),
}


def delta_e(lab1, lab2, formula: str = "2000") -> np.ndarray:
    """Colour difference of L*a*b* arrays (..., 3), broadcast against each other.

    formula: "76" (CIE 015), "94" (CIE 116, graphic arts), "94t" (textiles), "cmc" (CMC 2:1),
    "cmc11" (1:1), "2000" (CIEDE2000, Sharma, Wu & Dalal 2005). For CIE94 and CMC, lab1 is the
    reference. The delta_e_* functions take the formulas' parameters."""
    _spax.validate_delta_e_formula(formula)
    a, b = np.broadcast_arrays(np.asarray(lab1, float), np.asarray(lab2, float))
    return _FORMULAS[formula](np.ascontiguousarray(a), np.ascontiguousarray(b))


def _white_xyz(w) -> np.ndarray:
    return white(w) if isinstance(w, str) else np.asarray(w, float)


def adaptation_matrix(source_white, destination_white, method: str = "bradford") -> np.ndarray:
    """The 3x3 von Kries-type transform M^-1 diag(M w_dst / M w_src) M; whites as XYZ or illuminant names."""
    return _spax.adaptation_matrix(method, _white_xyz(source_white), _white_xyz(destination_white))


def adapt(xyz_values, source_white, destination_white, method: str = "bradford") -> np.ndarray:
    """Corresponding colours: XYZ (..., 3) seen under source_white, as seen under destination_white.
    method: xyz-scaling, von-kries, bradford, cat02, cat16 (full adaptation)."""
    m = adaptation_matrix(source_white, destination_white, method)
    return np.asarray(xyz_values, float) @ m.T


# --- materials ---------------------------------------------------------------------------------

def load_material(argument: PathLike, resolution: Optional[int] = None, seed: Optional[int] = None,
                  spectra: Optional[PathLike] = None) -> Material:
    """A MATERIAL as the commands take it: a .spax file, a folder of EXR maps, builtin:tile
    (resolution, seed) or builtin:chart (spectra)."""
    return _spax.load_material(os.fspath(argument), _options(resolution=resolution, seed=seed, spectra=spectra))


# --- commands ----------------------------------------------------------------------------------

def render(material: MaterialLike, illuminant: str = "D65", light: Union[str, Sequence[float]] = "dir:45,0",
           progress: Optional[Progress] = None, **options: Any) -> np.ndarray:
    """Relights a material: CIE XYZ per pixel, float32 (rows, columns, 3), with a fourth channel
    A (the share of rays that hit) when spp > 1 -- the values `spax render -o OUT.exr` writes.

    light: "dir:THETA,PHI", "point:X,Y,Z" or (theta, phi) in degrees. Other options as spax render's:
    intensity, view=(theta, phi), camera="ortho"|"pinhole", mode="spectral"|"rgb", rgb_space,
    rgb_method, size=(w, h), filter="bilinear"|"nearest", spp (default 1), no_shadows=True;
    and for built-in materials resolution, seed, spectra. A whole object by name ("builtin:vase",
    a mesh file) renders too, with mesh_units, mesh_size, mesh_up and assign="REGION=MODEL,...";
    its view defaults to (65, -90)."""
    if not isinstance(light, str):
        light = "dir:" + ",".join(str(v) for v in light)
    return _spax.render(_material(material), _options(illuminant=illuminant, light=light, **options), progress)


class Audit(NamedTuple):
    report: dict   #: audit.json's content
    images: dict   #: per illuminant: spectral and rgb (XYZ images), delta_e and counted (0/1) maps


def audit(material: MaterialLike, illuminants: Optional[Sequence[str]] = None, output: Optional[PathLike] = None,
          progress: Optional[Progress] = None, **options: Any) -> Audit:
    """Spectral against RGB relighting under each illuminant (default A, D65, F4, HP1, LED-B3):
    the ΔE00 statistics (as spax audit's audit.json) and the images. With output, spax audit's
    report folder is written there too. Options as spax audit's: rgb_space, rgb_method, size,
    light_theta, filter, spp."""
    text, images = _spax.audit(_material(material), _options(illuminants=illuminants, output=output, **options), progress)
    return Audit(json.loads(text), images)


class Fitted(NamedTuple):
    material: Material
    report: dict  #: what the command's --report writes


def _with_report(command: str, argv: list, report: Optional[PathLike], progress: Optional[Progress]) -> dict:
    with tempfile.TemporaryDirectory(prefix="spax-") as tmp:
        path = os.fspath(report) if report is not None else os.path.join(tmp, "report.json")
        _spax.run(command, argv + ["--report", path, "--quiet"], progress)
        with open(path) as f:
            return json.load(f)


def scan(capture: PathLike, output: PathLike, report: Optional[PathLike] = None, progress: Optional[Progress] = None,
         **options: Any) -> Fitted:
    """`spax scan CAPTURE -o OUTPUT`: the whole measurement to a material, written to output and
    returned. Options as spax scan's: model, fresnel, threads, clusters, pitch, tile_texels,
    fill_outliers, btf_components, btf_sampling. progress(label, fraction) follows the stages."""
    argv = [os.fspath(capture)] + _options(output=output, **options)
    result = _with_report("scan", argv, report, progress)
    return Fitted(read(os.fspath(output)), result)


def fit_brdf(measurement: PathLike, output: PathLike, report: Optional[PathLike] = None, **options: Any) -> Fitted:
    """`spax fit-brdf MEASUREMENT -o OUTPUT`: a gonioreflectometer's point list (ASTM E1392-style)
    or a MERL table fitted by one uniform material (Lambert + Ward, or Blinn-Phong), written to
    output and returned with the fit's report (model, metric, rel_rmse per band, params).
    Options as spax fit-brdf's: model ("ward-gm", "ward-duer", "ward", "blinn-phong", "all"),
    fresnel, isotropic, epsilon, html."""
    argv = [os.fspath(measurement)] + _options(output=output, **options)
    result = _with_report("fit-brdf", argv, report, None)
    return Fitted(read(os.fspath(output)), result)


def fit_images(output: PathLike, images: PathLike, lights: PathLike, progress: Optional[Progress] = None,
               **options: Any) -> Material:
    """`spax fit-images --images LIST --lights DIRS -o OUTPUT`: single-view multi-light images to
    a material, written to output and returned. Options as spax fit-images's: intensities, mask,
    model, fresnel, pitch, hold_out, normals_out, threads."""
    _spax.run("fit-images", _options(images=images, lights=lights, output=output, **options) + ["--quiet"], progress)
    return read(os.fspath(output))


def simulate(output: PathLike, material: str = "builtin:tile", progress: Optional[Progress] = None, **options: Any) -> None:
    """`spax simulate`: the virtual scanner's capture of a material into the folder output.
    Options as spax simulate's: device, resolution, turntable_steps, exposures, noise, seed, ..."""
    _spax.run("simulate", _options(material=material, output=output, **options) + ["--quiet"], progress)


def run(command: str, *arguments: PathLike, progress: Optional[Progress] = None, **options: Any) -> int:
    """Any of scan, fit-images, fit-brdf, simulate, view, export, lights, hdr, geometry, in this process:
    run("view", "m.spax", output="page") is `spax view m.spax -o page`."""
    return _spax.run(command, [os.fspath(a) for a in arguments] + _options(**options), progress)

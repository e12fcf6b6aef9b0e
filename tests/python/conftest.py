"""Shared fixtures for the validation tests: where the tools are, how to run
them, EXR I/O through OpenImageIO, and an independent numpy implementation of
the conventions (docs/conventions.md) to check the C++ tools against."""
import os
import subprocess
from pathlib import Path

import numpy as np
import OpenImageIO as oiio
import pytest

BIN_DIR = Path(os.environ.get("BRDFIBL_BIN_DIR", Path(__file__).resolve().parents[2] / "build" / "bin"))
SOURCE_DIR = Path(os.environ.get("BRDFIBL_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BLENDER_WORLDS = Path("/usr/share/blender/datafiles/studiolights/world")
# Sanitized builds run the tools several times slower; ctest sets the factor
# (tests/CMakeLists.txt, BRDFIBL_TEST_TIMEOUT_SCALE) for every timeout below.
TIMEOUT_SCALE = float(os.environ.get("BRDFIBL_TIMEOUT_SCALE", "1"))


def scaled(seconds):
    """A wall-clock limit in seconds, longer in sanitized builds."""
    return seconds * TIMEOUT_SCALE


def tool(name):
    path = BIN_DIR / name
    if not path.exists():
        raise FileNotFoundError(f"{path} not built")
    return str(path)


def run(name, *args, check=True):
    """Runs a tool; returns the CompletedProcess (text mode)."""
    proc = subprocess.run([tool(name), *map(str, args)], capture_output=True, text=True, timeout=scaled(600))
    if check and proc.returncode != 0:
        raise AssertionError(f"{name} {' '.join(map(str, args))} exited {proc.returncode}: {proc.stderr}")
    return proc


def render_file(tmp_path, name, brdf, *args, check=True, png=False):
    """brdf-render --quiet on one BRDF (a file name under brdfs/, or a path) into tmp_path/NAME.exr
    (with png, also NAME.png). Returns (CompletedProcess, the EXR's path)."""
    exr = tmp_path / f"{name}.exr"
    export = exr.with_suffix("") if png else exr
    proc = run("brdf-render", SOURCE_DIR / "brdfs" / brdf, "--quiet", "--export", export, *args, check=check)
    return proc, exr


def render(tmp_path, name, brdf, *args, png=False):
    """render_file, then its EXR read: (pixels, attrs)."""
    return read_exr(render_file(tmp_path, name, brdf, *args, png=png)[1])


def blender_cube(tmp_path_factory, name, face_size):
    """Blender's NAME.exr HDRI as a cube of face_size (--sanitize: some have negative texels); skips the
    test without blender-data."""
    src = BLENDER_WORLDS / f"{name}.exr"
    if not src.exists():
        pytest.skip("blender-data is not installed (scripts/install-deps.sh installs it)")
    cube = tmp_path_factory.mktemp(name) / f"{name}.exr"
    run("latlong2cube", src, "-o", cube, "--face-size", face_size, "--sanitize")
    return cube


def one_line(proc, *words):
    """A refusal's stderr: exactly one line, holding every word given; returns it."""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    for w in words:
        assert w in lines[0], lines[0]
    return lines[0]


def read_exr(path):
    """Returns (pixels float32 HxWxC, {attribute: value})."""
    inp = oiio.ImageInput.open(str(path))
    assert inp, oiio.geterror()
    spec = inp.spec()
    pixels = inp.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)
    attrs = {a.name: a.value for a in spec.extra_attribs}
    inp.close()
    return np.asarray(pixels, dtype=np.float32).reshape(spec.height, spec.width, spec.nchannels), attrs


def write_exr(path, pixels, attrs=None):
    pixels = np.ascontiguousarray(pixels, dtype=np.float32)
    if pixels.ndim == 2:
        pixels = pixels[:, :, None]
    h, w, c = pixels.shape
    spec = oiio.ImageSpec(w, h, c, oiio.FLOAT)
    for k, v in (attrs or {}).items():
        spec.attribute(k, v)
    out = oiio.ImageOutput.create(str(path))
    assert out.open(str(path), spec), oiio.geterror()
    assert out.write_image(pixels)
    out.close()


# ---- The conventions, written again independently of libcommon ----

def latlong_directions(w, h):
    """Unit direction of every texel centre, shape (h, w, 3)."""
    u = (np.arange(w) + 0.5) / w
    v = (np.arange(h) + 0.5) / h
    phi = 2 * np.pi * u[None, :]
    theta = np.pi * v[:, None]
    return np.stack(np.broadcast_arrays(-np.sin(theta) * np.sin(phi), np.cos(theta),
                                        np.sin(theta) * np.cos(phi)), axis=-1)


def latlong_solid_angles(w, h):
    """Exact texel solid angle per row, shape (h, 1)."""
    j = np.arange(h)
    return ((2 * np.pi / w) * (np.cos(np.pi * j / h) - np.cos(np.pi * (j + 1) / h)))[:, None]


FACE_NAMES = ["+X", "-X", "+Y", "-Y", "+Z", "-Z"]


def face_direction(face, a, b):
    one = np.ones_like(a)
    return {
        0: (one, -b, -a), 1: (-one, -b, a), 2: (a, one, b),
        3: (a, -one, -b), 4: (a, -b, one), 5: (-a, -b, -one),
    }[face]


def cube_directions(f):
    """Unit centre directions, shape (6, f, f, 3), [face, j, i]."""
    s = (np.arange(f) + 0.5) / f * 2 - 1
    a, b = np.meshgrid(s, s)  # a varies along i (columns), b along j (rows)
    dirs = np.stack([np.stack(face_direction(k, a, b), axis=-1) for k in range(6)])
    return dirs / np.linalg.norm(dirs, axis=-1, keepdims=True)


def cube_solid_angles(f):
    """Exact texel solid angles of one face, shape (f, f), [j, i]."""
    edges = np.arange(f + 1) / f * 2 - 1
    x, y = np.meshgrid(edges, edges)
    area = np.arctan2(x * y, np.sqrt(x * x + y * y + 1))
    return area[:-1, :-1] - area[1:, :-1] - area[:-1, 1:] + area[1:, 1:]


def direction_to_latlong_pixel(d, w, h):
    phi = np.arctan2(-d[..., 0], d[..., 2]) % (2 * np.pi)
    theta = np.arccos(np.clip(d[..., 1] / np.linalg.norm(d, axis=-1), -1, 1))
    i = np.minimum((phi / (2 * np.pi) * w).astype(int), w - 1)
    j = np.minimum((theta / np.pi * h).astype(int), h - 1)
    return i, j


def strip_faces(pixels):
    """Splits a 6F x F strip image into (6, F, F, C)."""
    f = pixels.shape[0]
    return np.stack([pixels[:, k * f:(k + 1) * f] for k in range(6)])


@pytest.fixture
def blender_worlds():
    maps = sorted(BLENDER_WORLDS.glob("*.exr"))
    if not maps:
        pytest.skip("blender-data is not installed (scripts/install-deps.sh installs it)")
    return maps

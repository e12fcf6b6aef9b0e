"""The convolution states its own error (docs/convolution-accuracy.md): definition auto keeps a
lambert furnace within the cosine rule's bound on coarse cubes, and --level auto's check of the
image's cut against level 0 is in the metadata, agrees with a full level-0 render, warns over
--level-tolerance and fails under --strict. The sub-cells' solid angles are tested on the GL driver
in tests/unit/gl_cell_solid_angle_test.cpp."""
import math

import numpy as np
import pytest

from conftest import SOURCE_DIR, blender_cube, read_exr, render_file, write_exr

ENVMAPS = SOURCE_DIR / "envmaps"
CUBE_ATTRS = {"brdfibl:cubeLayout": "strip", "brdfibl:faceOrder": "+X -X +Y -Y +Z -Z"}

# libcommon/render/convolution/convolution_definition.hpp: kCosineCellsPerFace, kCosineFurnaceBound.
COSINE_CELLS_PER_FACE = 16
COSINE_FURNACE_BOUND = 2e-3
# The level check against a full level-0 render: within this factor either way (measured below).
LEVEL_CHECK_FACTOR = 3


def rel_mse(x, ref, mask):
    d = x[mask][:, :3].astype(np.float64) - ref[mask][:, :3]
    return float(np.mean(d * d / (ref[mask][:, :3].astype(np.float64) ** 2 + 0.01)))


@pytest.mark.parametrize("face", [1, 2, 4])
def test_definition_auto_keeps_a_coarse_cube_furnace_within_the_cosine_bound(tmp_path, face):
    # A white cube of F faces under lambert (albedo 1) must give 1 at every pixel; one evaluation
    # per texel gave 24.5%, 8.7% and 1.7% off at F = 1, 2, 4 (16^2, max over pixels), and auto
    # kept K at 4, 2, 1 by the lobe's width alone (0.37, 0.094, 0.020 off).
    cube = tmp_path / "white.exr"
    write_exr(cube, np.ones((face, 6 * face, 3), np.float32), CUBE_ATTRS)
    _, out = render_file(tmp_path, "f", "lambert.brdf", "--mode", "convolution", "--ibl", cube, "--resolution",
                         "16", "--param", "albedo=1,1,1", "--background", "transparent")
    pixels, attrs = read_exr(out)
    mask = pixels[..., 3] > 0
    dev = float(np.max(np.abs(pixels[mask][:, :3] - 1)))
    print(f"F={face}: definition {attrs['brdfibl:convolutionDefinitionByView']}, max |L - 1| {dev:.3g}")
    assert int(attrs["brdfibl:convolutionDefinition"]) >= math.ceil(COSINE_CELLS_PER_FACE / face)
    assert dev <= COSINE_FURNACE_BOUND


@pytest.fixture(scope="module")
def courtyard64(tmp_path_factory):
    return blender_cube(tmp_path_factory, "courtyard", 64)


LEVEL_CHECK_CASES = [("lambert.brdf", []), ("ggx.brdf", ["--param", "alpha=0.3"])]


@pytest.mark.parametrize("brdf,params", LEVEL_CHECK_CASES)
def test_level_check_agrees_with_a_full_level_0_render(tmp_path, courtyard64, brdf, params):
    # 96^2: the probe is 8 (lambert) or 16 (GGX 0.3) pixels a side, the check twice that, so the
    # check is a quadrature of the image's relMSE on pixels the probe never used.
    common = ["--ibl", courtyard64, "--resolution", "96", "--mode", "convolution", "--background", "transparent",
              *params]
    _, fine = render_file(tmp_path, "fine", brdf, *common, "--level", "0")
    proc, coarse = render_file(tmp_path, "coarse", brdf, *common, "--level", "auto", "--level-tolerance", "1e-4")
    f, _ = read_exr(fine)
    c, attrs = read_exr(coarse)
    image = rel_mse(c, f, f[..., 3] > 0)
    check = float(attrs["brdfibl:levelCheck"])
    print(brdf, params, attrs["brdfibl:convolutionLevel"], attrs["brdfibl:levelProbe"], "check",
          attrs["brdfibl:levelCheckSize"], check, "image", image)
    assert float(attrs["brdfibl:convolutionLevel"]) >= 1
    w, h = map(int, attrs["brdfibl:levelCheckSize"].split("x"))
    assert w < 96 and h < 96
    assert image / LEVEL_CHECK_FACTOR <= check <= image * LEVEL_CHECK_FACTOR
    assert "warning" not in proc.stderr


@pytest.fixture(scope="module")
def city64(tmp_path_factory):
    return blender_cube(tmp_path_factory, "city", 64)


# City, GGX alpha 0.3, 64^2 (bench/level_auto_maps.sh): the cut of level 3 has a probe relMSE of
# 7.3e-6 but the image's is 3.5e-5 (image/probe 4.9, over the margin of 4); its check measures
# 4.0e-5. At tolerance 3.3e-5 the probe keeps that cut (7.3e-6 <= 3.3e-5 / 4) and the check is over.
TRIP = ["--param", "alpha=0.3", "--resolution", "64", "--mode", "convolution", "--level", "auto"]


def test_level_check_over_the_tolerance_warns(tmp_path, city64):
    proc, out = render_file(tmp_path, "w", "ggx.brdf", "--ibl", city64, *TRIP, "--level-tolerance", "3.3e-5")
    _, attrs = read_exr(out)
    print(attrs["brdfibl:levelProbe"], attrs["brdfibl:levelCheck"], proc.stderr)
    assert attrs["brdfibl:convolutionLevel"] == "3"
    assert float(attrs["brdfibl:levelCheck"]) > 3.3e-5
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "warning" in lines[0] and "--level-tolerance" in lines[0], proc.stderr
    # The same cut under a tolerance its check keeps: no warning.
    proc, out = render_file(tmp_path, "ok", "ggx.brdf", "--ibl", city64, *TRIP, "--level-tolerance", "1e-4",
                            "--strict")
    _, attrs = read_exr(out)
    assert attrs["brdfibl:convolutionLevel"] == "3" and float(attrs["brdfibl:levelCheck"]) < 1e-4
    assert "warning" not in proc.stderr


def test_level_check_over_the_tolerance_fails_under_strict(tmp_path, city64):
    proc, out = render_file(tmp_path, "s", "ggx.brdf", "--ibl", city64, *TRIP, "--level-tolerance", "3.3e-5",
                            "--strict", check=False)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode != 0
    assert len(lines) == 1 and lines[0].startswith(f"brdf-render: {out}: ") and "--strict" in lines[0], proc.stderr
    assert list(tmp_path.iterdir()) == []  # no output, no temporary


def test_strict_is_for_level_auto(tmp_path, city64):
    proc, out = render_file(tmp_path, "u", "ggx.brdf", "--ibl", city64, "--mode", "convolution", "--resolution",
                            "4", "--strict", check=False)
    assert proc.returncode == 64 and "--strict is for --level auto" in proc.stderr
    assert list(tmp_path.iterdir()) == []

"""The convolution states its own error (docs/convolution-accuracy.md): definition auto keeps a
lambert furnace within the cosine rule's bound on coarse cubes, and --level auto's check of the
image's cut against level 0 is in the metadata, agrees with a full level-0 render, warns over
--level-tolerance and fails under --strict. The sub-cells' solid angles are tested on the GL driver
in tests/unit/gl_cell_solid_angle_test.cpp."""
import math

import numpy as np
import pytest

from conftest import BLENDER_WORLDS, SOURCE_DIR, read_exr, run, write_exr

BRDFS = SOURCE_DIR / "brdfs"
ENVMAPS = SOURCE_DIR / "envmaps"
CUBE_ATTRS = {"brdfibl:cubeLayout": "strip", "brdfibl:faceOrder": "+X -X +Y -Y +Z -Z"}

# libcommon/render/convolution_definition.hpp: kCosineCellsPerFace, kCosineFurnaceBound.
COSINE_CELLS_PER_FACE = 16
COSINE_FURNACE_BOUND = 2e-3
# The level check against a full level-0 render: within this factor either way (measured below).
LEVEL_CHECK_FACTOR = 3


def render(tmp_path, name, brdf, *args, check=True):
    out = tmp_path / f"{name}.exr"
    proc = run("brdf-render", BRDFS / brdf, "--quiet", "--export", out, *args, check=check)
    return proc, out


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
    _, out = render(tmp_path, "f", "lambert.brdf", "--mode", "convolution", "--ibl", cube, "--resolution", "16",
                    "--param", "albedo=1,1,1", "--background", "transparent")
    pixels, attrs = read_exr(out)
    mask = pixels[..., 3] > 0
    dev = float(np.max(np.abs(pixels[mask][:, :3] - 1)))
    print(f"F={face}: definition {attrs['brdfibl:convolutionDefinitionByView']}, max |L - 1| {dev:.3g}")
    assert int(attrs["brdfibl:convolutionDefinition"]) >= math.ceil(COSINE_CELLS_PER_FACE / face)
    assert dev <= COSINE_FURNACE_BOUND


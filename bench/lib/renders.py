"""What the Python benches share: a build's tools run with their data, a shipped or Blender map
as a cube and its distribution, an EXR render read with its metadata, and CONVENTIONS' relMSE
over the object pixels."""
import os
import subprocess
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

BLENDER_WORLDS = Path("/usr/share/blender/datafiles/studiolights/world")


def tool_env(build):
    """The environment a build's tools find their data (shaders, maps, BRDFs) in."""
    return dict(os.environ, BRDFIBL_DATA_DIR=str(Path(build) / "share/brdf-ibl"))


def run_tool(build, tool, *args, quiet=False):
    """build/bin/TOOL ARGS, failing the bench on a non-zero exit (quiet: its output dropped)."""
    subprocess.run([str(Path(build) / "bin" / tool), *map(str, args)], check=True, env=tool_env(build),
                   capture_output=quiet)


def environment_files(build, folder, env, face):
    """(cube, distribution) in folder for envmaps/ENV.exr or else Blender's ENV.exr (sanitized:
    Blender's maps hold NaN and negative texels), at face size face; made once."""
    cube, cdf = Path(folder) / f"{env}.cube.exr", Path(folder) / f"{env}.envcdf"
    if not cube.exists():
        src = Path(__file__).resolve().parents[2] / f"envmaps/{env}.exr"
        blender = not src.exists()
        run_tool(build, "latlong2cube", *(["--sanitize"] if blender else []), "--face-size", face,
                 BLENDER_WORLDS / f"{env}.exr" if blender else src, "-o", cube, quiet=True)
        run_tool(build, "envcdf", "build", cube, "-o", cdf, quiet=True)
    return cube, cdf


def read_exr(path):
    """(pixels float32 H x W x C, {attribute: value}) of an image file."""
    inp = oiio.ImageInput.open(str(path))
    spec = inp.spec()
    px = np.asarray(inp.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)).reshape(spec.height, spec.width, -1)
    attrs = {a.name: a.value for a in spec.extra_attribs}
    inp.close()
    return px, attrs


def rel_mse(x, ref, mask):
    """mean (x - y)^2 / (y^2 + 0.01) over the masked pixels' R, G, B."""
    y = ref[mask][:, :3].astype(np.float64)
    return float(np.mean((x[mask][:, :3] - y) ** 2 / (y * y + 0.01)))

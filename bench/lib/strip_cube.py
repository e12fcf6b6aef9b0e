"""Writes the benchmarks' test cube: a float32 `strip` cube EXR (6F x F, the
layout and face order in its metadata, as every cube reader checks), one texel
of +Z 1e8 times the rest so that the distribution is as skewed as a sun's.
Usage: strip_cube.py PATH FACES ones|random [COMPRESSION]
  ones:   every other texel 1 (compresses to almost nothing)
  random: uniform in [0, 1) from a fixed seed (every texel its own, as a real map)"""
import sys

import numpy as np
import OpenImageIO as oiio

path, f, fill = sys.argv[1], int(sys.argv[2]), sys.argv[3]
compression = sys.argv[4] if len(sys.argv) > 4 else None
if fill == "ones":
    px = np.ones((f, 6 * f, 3), np.float32)
elif fill == "random":
    px = np.random.default_rng(1).random((f, 6 * f, 3), dtype=np.float32)
else:
    sys.exit(f"strip_cube.py: fill {fill!r}: give ones or random")
px[f // 3, 4 * f + f // 2] = 1e8
spec = oiio.ImageSpec(6 * f, f, 3, oiio.FLOAT)
spec.attribute("brdfibl:cubeLayout", "strip")
spec.attribute("brdfibl:faceOrder", "+X -X +Y -Y +Z -Z")
if compression:
    spec.attribute("compression", compression)
out = oiio.ImageOutput.create(path)
if not out or not out.open(path, spec) or not out.write_image(px) or not out.close():
    sys.exit(f"strip_cube.py: {path}: {oiio.geterror()}")

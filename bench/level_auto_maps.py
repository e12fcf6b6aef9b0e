"""The body of bench/level_auto_maps.sh (see there). Prints one table and a summary."""
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

build = Path(sys.argv[1]).resolve()
here = Path(__file__).resolve().parents[1]
worlds = Path("/usr/share/blender/datafiles/studiolights/world")
maps = sorted(worlds.glob("*.exr"))
if not maps:
    sys.exit("bench: blender-data's world maps are not installed")
tolerance = 1e-4
brdfs = [("lambert", "lambert.brdf", []), ("ggx 0.5", "ggx.brdf", ["--param", "alpha=0.5"]),
         ("ggx 0.3", "ggx.brdf", ["--param", "alpha=0.3"]), ("ggx 0.15", "ggx.brdf", ["--param", "alpha=0.15"]),
         ("ggx 0.1", "ggx.brdf", ["--param", "alpha=0.1"]), ("ward", "ward.brdf", [])]
cameras = [("ortho", []), ("persp", ["--camera", "persp"])]


def render(cube, brdf, params, camera, out, *level):
    subprocess.run([str(build / "bin/brdf-render"), str(here / "brdfs" / brdf), *params, "--ibl", str(cube),
                    "--mode", "convolution", "--resolution", "64", "--background", "transparent", *camera,
                    "--export", str(out), "--quiet", *level], check=True)
    inp = oiio.ImageInput.open(str(out))
    attrs = {a.name: a.value for a in inp.spec().extra_attribs}
    pixels = inp.read_image(format=oiio.FLOAT)
    inp.close()
    return pixels, attrs


over, ratios, checks, warned, rows = 0, [], [], 0, 0
print(f"{'map':<10} {'brdf':<9} {'camera':<6} {'level':>5} {'texels':>6} {'probe':>9} {'image':>9} {'ratio':>6} "
      f"{'check':>9} {'size':>5} {'im/chk':>6}")
with tempfile.TemporaryDirectory() as t:
    tmp = Path(t)
    for m in maps:
        cube = tmp / "cube.exr"
        subprocess.run([str(build / "bin/latlong2cube"), str(m), "-o", str(cube), "--face-size", "64", "--sanitize"],
                       check=True, capture_output=True)
        for label, brdf, params in brdfs:
            for cam, camera in cameras:
                fine, _ = render(cube, brdf, params, camera, tmp / "f.exr", "--level", "0")
                auto, a = render(cube, brdf, params, camera, tmp / "a.exr", "--level", "auto", "--level-tolerance",
                                 str(tolerance))
                mask = fine[..., 3] > 0
                d = auto[mask][:, :3].astype(np.float64) - fine[mask][:, :3]
                e = float(np.mean(d * d / (fine[mask][:, :3].astype(np.float64) ** 2 + 0.01)))
                level = a["brdfibl:convolutionLevel"]
                probes = dict(p.split(":") for p in a.get("brdfibl:levelProbe", "").split())
                probe = float(probes[level]) if level in probes else None
                rows += 1
                flag = ""
                if e > tolerance:
                    over += 1
                    flag = " OVER"
                if probe:
                    ratios.append(e / probe)
                # The render's own check of its cut (brdfibl:levelCheck; 0 when it kept level 0).
                check = float(a.get("brdfibl:levelCheck", "nan"))
                if check > tolerance:
                    warned += 1
                    flag += " WARNED"
                if probe and check > 0:
                    checks.append(e / check)
                print(f"{m.stem:<10} {label:<9} {cam:<6} {level:>5} {a['brdfibl:convolutionTexels']:>6} "
                      f"{probe if probe else float('nan'):9.2e} {e:9.2e} {e / probe if probe else float('nan'):6.2f} "
                      f"{check:9.2e} {a.get('brdfibl:levelCheckSize', '-'):>5} "
                      f"{e / check if probe and check > 0 else float('nan'):6.2f}{flag}", flush=True)
print(f"{rows} renders, {over} over the tolerance {tolerance:g}; image/probe over {len(ratios)} cuts: "
      f"median {np.median(ratios):.2f}, max {max(ratios):.2f}")
if checks:
    print(f"image/check over {len(checks)} cuts: median {np.median(checks):.2f}, min {min(checks):.2f}, "
          f"max {max(checks):.2f}; {warned} renders warned (check over the tolerance)")

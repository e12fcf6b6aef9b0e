"""The body of bench/convolution.sh (see there). Prints one table."""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import OpenImageIO as oiio

import os

build, faces = Path(sys.argv[1]).resolve(), [int(f) for f in sys.argv[2].split()]
# BASE_BUILD: a second build whose rows run right before each of this build's, on the same load.
base = Path(os.environ["BASE_BUILD"]).resolve() if os.environ.get("BASE_BUILD") else None
only = os.environ.get("BENCH_BRDFS", "").split(",") if os.environ.get("BENCH_BRDFS") else None
here = Path(__file__).resolve().parents[1]
hdri = Path("/usr/share/blender/datafiles/studiolights/world/courtyard.exr")
if not hdri.exists():
    hdri = here / "envmaps/studio.exr"
res = 128
brdfs = [("ggx a=0.3", "ggx.brdf", ["--param", "alpha=0.3"]), ("ggx a=0.01", "ggx.brdf", ["--param", "alpha=0.01"]),
         ("lambert", "lambert.brdf", [])]
target = 1e-4


def attrs(path):
    inp = oiio.ImageInput.open(str(path))
    a = {x.name: x.value for x in inp.spec().extra_attribs}
    inp.close()
    return a


def render(tmp, cube, name, brdf, params, *extra, build=build):
    out = tmp / f"{name}.exr"
    env = dict(os.environ, BRDFIBL_DATA_DIR=str(build / "share/brdf-ibl"))
    subprocess.run([str(build / "bin/brdf-render"), str(here / "brdfs" / brdf), *params, "--ibl", str(cube),
                    "--mode", "convolution", "--resolution", str(res), "--export", str(out), "--quiet", *extra],
                   check=True, env=env)
    return attrs(out)



def print_row(f, label, full, fast, reached, who):
    s = float(full["brdfibl:renderSeconds"])
    texels = int(full["brdfibl:texelsVisited"])
    k = int(full["brdfibl:convolutionDefinition"])
    rate = full["rate"] / 1e6  # object pixels x texels x K^2 per second
    rs = f"{reached:9.3f} {reached / s:6.3f}" if reached is not None else f"{'never':>9} {'-':>6}"
    print(f"{who:<4} {f:>5} {label:<10} {k:>2} {s:8.2f} {texels:>8} {rate:8.0f} | {fast['brdfibl:convolutionLevel']:>8} "
          f"{int(fast['brdfibl:texelsVisited']):>8} {rs} {float(fast['brdfibl:renderSeconds']):7.2f} "
          f"{float(fast['brdfibl:planSeconds']):6.2f} {full['brdfibl:convolutionDefinitionByView']}", flush=True)


with tempfile.TemporaryDirectory() as t:
    tmp = Path(t)
    print(f"brdf-render --mode convolution, {res}x{res}, {hdri.name}", flush=True)
    print(f"{'run':<4} {'faces':>5} {'brdf':<10} {'K':>2} {'full s':>8} {'texels':>8} {'Mevals/s':>8} | "
          f"{'auto lvl':>8} {'texels':>8} {'to 1e-4 s':>9} {'ratio':>6} {'all s':>7} {'plan s':>6} K by view")
    for f in faces:
        cube = tmp / f"cube{f}.exr"
        subprocess.run([str(build / "bin/latlong2cube"), str(hdri), "-o", str(cube), "--face-size", str(f),
                        "--sanitize"], check=True, capture_output=True)
        for label, brdf, params in brdfs:
            if only and label not in only:
                continue
            for who, b in ([("base", base)] if base else []) + [("new", build)]:
                full = render(tmp, cube, "full", brdf, params, "--level", "0", "--convolution-order", "linear",
                              "--stats", str(tmp / "stats.json"), build=b)
                full["rate"] = json.loads((tmp / "stats.json").read_text())[0]["object_samples_per_second"]
                log = tmp / "log.csv"
                # --level-tolerance at the target: the coarsest cut whose probe stays within target / 4.
                fast = render(tmp, cube, "fast", brdf, params, "--level", "auto", "--convolution-order",
                              "luminance", "--level-tolerance", str(target), "--passes", "64", "--reference",
                              str(tmp / "full.exr"), "--error-log", str(log), build=b)
                reached = None
                for line in log.read_text().splitlines()[1:]:
                    v = line.split(",")
                    if float(v[4]) <= target:
                        reached = float(v[2])
                        break
                print_row(f, label, full, fast, reached, who)
    print(f"renderer: {full['brdfibl:glRenderer']}; ratio = seconds to relMSE {target:g} / full seconds")
    print("seed (BRDF Explorer's convolution, Radeon RX580): 12.9 s for a 128x128x6 cube, 218 s for 512x512x6")

"""The body of bench/mis_cost.sh (see there)."""
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import OpenImageIO as oiio

build = Path(sys.argv[1]).resolve()
here = Path(__file__).resolve().parents[1]
res, spp, runs = (int(os.environ.get(k, d)) for k, d in (("RES", 128), ("SPP", 256), ("RUNS", 5)))
data = dict(os.environ, BRDFIBL_DATA_DIR=str(build / "share/brdf-ibl"))
brdfs = {"lambert": [], "ggx-0.1": ["--param", "alpha=0.1"], "ward": []}


def seconds(path):
    inp = oiio.ImageInput.open(str(path))
    value = float(inp.spec().get_string_attribute("brdfibl:renderSeconds"))
    inp.close()
    return value


with tempfile.TemporaryDirectory() as t:
    tmp = Path(t)
    cube, cdf = tmp / "studio.exr", tmp / "studio.envcdf"
    subprocess.run([build / "bin/latlong2cube", here / "envmaps/studio.exr", "-o", cube], check=True, env=data)
    subprocess.run([build / "bin/envcdf", "build", cube, "-o", cdf], check=True, env=data)
    ratios = []
    for name, params in brdfs.items():
        times = {0: [], 1: []}
        for _ in range(runs):
            for fraction in (0, 1):
                out = tmp / "r.exr"
                subprocess.run([build / "bin/brdf-render", here / f"brdfs/{name.split('-')[0]}.brdf", *params, "--ibl",
                                cube, "--cdf", cdf, "--mode", "mis", "--mis-env-fraction", str(fraction), "--resolution",
                                str(res), "--samples", "16", "--passes", str(spp // 16), "--quiet", "--export", out],
                               check=True, env=data)
                times[fraction].append(seconds(out))
        ratio = statistics.median(times[0]) / statistics.median(times[1])
        ratios.append(ratio)
        print(f"{name:10s} BRDF-only {statistics.median(times[0]):.3f} s, environment-only "
              f"{statistics.median(times[1]):.3f} s: ratio {ratio:.2f}")
    print(f"--mis-cost {statistics.median(ratios):.2g}")

"""The body of bench/render.sh (see there). Prints one table."""
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

build, runs, budget, ref_spp = Path(sys.argv[1]).resolve(), int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
here = Path(__file__).resolve().parents[1]
hdri = Path("/usr/share/blender/datafiles/studiolights/world/courtyard.exr")
res = 256
modes = ["uniform", "env-is", "brdf-is", "mis", "mis-compensated"]


def read(path):
    inp = oiio.ImageInput.open(str(path))
    spec = inp.spec()
    px = np.asarray(inp.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)).reshape(spec.height, spec.width, -1)
    attrs = {a.name: a.value for a in spec.extra_attribs}
    inp.close()
    return px, attrs


def render(tmp, name, mode, spp, seed=0):
    out = Path(tmp) / name
    subprocess.run([str(build / "bin/brdf-render"), str(here / "brdfs/ggx.brdf"), "--param", "alpha=0.1",
                    "--ibl", str(tmp / "cube.exr"), "--mode", mode.split("-compensated")[0],
                    "--resolution", str(res), "--samples", str(spp), "--seed", str(seed), "--export", str(out),
                    "--quiet"] + (["--cdf", str(tmp / "cube.envcdf")] if mode in ("env-is", "mis") else [])
                   + (["--cdf", str(tmp / "comp.envcdf")] if mode == "mis-compensated" else []),
                   check=True)
    return read(f"{out}.exr")


x = ((np.arange(res) + 0.5) / res * 2 - 1) * 1.1
xx, yy = np.meshgrid(x, x)
mask = xx * xx + yy * yy < 1
objects = int(mask.sum())

with tempfile.TemporaryDirectory() as t:
    tmp = Path(t)
    subprocess.run([str(build / "bin/latlong2cube"), str(hdri), "-o", str(tmp / "cube.exr"), "--sanitize"],
                   check=True, capture_output=True)
    subprocess.run([str(build / "bin/envcdf"), "build", str(tmp / "cube.exr"), "-o", str(tmp / "cube.envcdf")],
                   check=True, capture_output=True)
    subprocess.run([str(build / "bin/envcdf"), "build", str(tmp / "cube.exr"), "-o", str(tmp / "comp.envcdf"),
                    "--mis-compensation"], check=True, capture_output=True)
    ref, ref_attrs = render(tmp, "ref", "mis", ref_spp, seed=12345)
    renderer = ref_attrs.get("brdfibl:glRenderer", "?")
    y = ref[mask][:, :3]
    rate = {}
    for mode in modes:
        sps = []
        for r in range(runs):
            _, a = render(tmp, f"{mode}-rate", mode, 512, seed=r + 1)
            sps.append(objects * 512 / float(a["brdfibl:renderSeconds"]))
        rate[mode] = statistics.median(sps)
    print(f"GGX alpha 0.1, sphere {res}x{res}, {hdri.name}; {renderer}; reference mis {ref_spp} spp;"
          f" fixed time {budget} s; median of {runs} runs")
    print(f"{'mode':16s} {'M samples/s':>12s} {'spp in T':>9s} {'seconds':>8s} {'relMSE':>10s} {'efficiency':>11s}")
    eff = {}
    for mode in modes:
        spp = max(2, int(budget * rate[mode] / objects) // 2 * 2)
        img, a = render(tmp, f"{mode}-fixed", mode, spp, seed=777)
        secs = float(a["brdfibl:renderSeconds"])
        xm = img[mask][:, :3]
        rel = float(np.mean((xm - y) ** 2 / (y * y + 0.01)))
        eff[mode] = 1 / (rel * secs)
        print(f"{mode:16s} {rate[mode] / 1e6:12.2f} {spp:9d} {secs:8.3f} {rel:10.3e} {eff[mode]:11.1f}")
    print(f"mis cost per sample over env-is: {rate['env-is'] / rate['mis']:.2f}x")
    best_single = max(eff[m] for m in modes if not m.startswith("mis"))
    print(f"mis efficiency / best single technique: {eff['mis'] / best_single:.2f}"
          f" (compensated: {eff['mis-compensated'] / best_single:.2f})")

"""The body of bench/samplers.sh (see there). Prints one row per scene and mode, then medians."""
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

build = Path(sys.argv[1]).resolve()
here = Path(__file__).resolve().parents[1]
res, spp, runs, face = (int(os.environ.get(k, d)) for k, d in (("RES", 48), ("SPP", 256), ("RUNS", 3), ("FACE", 64)))
worlds = Path("/usr/share/blender/datafiles/studiolights/world")
materials = {"lambert": ("lambert", []), "blinn-phong": ("blinn_phong", []),
             "ward-aniso": ("ward", ["alpha=0.15", "anisotropy=0.8"]), "ggx-0.3": ("ggx", ["alpha=0.3"]),
             "ggx-0.05": ("ggx", ["alpha=0.05"]), "disney": ("disney", [])}
envs = {"sky-sun": here / "envmaps/sky-sun.exr", "studio": here / "envmaps/studio.exr",
        "sunrise": worlds / "sunrise.exr", "forest": worlds / "forest.exr"}
envs = {k: v for k, v in envs.items() if v.exists()}
scenes = os.environ.get("SCENES", " ".join(f"{m}@{e}" for m in materials for e in envs)).split()
modes = os.environ.get("MODES", "uniform env-is brdf-is mis").split()
data = dict(os.environ, BRDFIBL_DATA_DIR=str(build / "share/brdf-ibl"))


def read(path):
    inp = oiio.ImageInput.open(str(path))
    spec = inp.spec()
    px = np.asarray(inp.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)).reshape(spec.height, spec.width, -1)
    attrs = {a.name: a.value for a in spec.extra_attribs}
    inp.close()
    return px, attrs


def render(tmp, scene, *args):
    material, env = scene.split("@")
    stem, params = materials[material]
    out = Path(tmp) / "x"
    cmd = [str(build / "bin/brdf-render"), str(here / f"brdfs/{stem}.brdf"), "--ibl", str(Path(tmp) / f"{env}.exr"),
           "--resolution", str(res), "--background", "black", "--export", str(out), "--quiet",
           *sum((["--param", p] for p in params), []), *args]
    subprocess.run(cmd, check=True, env=data)
    return read(f"{out}.exr")


def rel_mse(x, ref, mask):
    return float(np.mean((x[mask][:, :3] - ref[mask][:, :3]) ** 2 / (ref[mask][:, :3] ** 2 + 0.01)))


print(f"# bench/samplers.sh: {res}x{res}, {spp} spp, {runs} seeds, cube face {face}, build {build}")
print(f"{'scene':28s} {'mode':8s} {'relMSE random':>14s} {'relMSE sobol':>13s} {'ratio':>7s} "
      f"{'cost ratio':>10s} {'eff. gain':>9s}")
rows = []
with tempfile.TemporaryDirectory() as tmp:
    for env in sorted({s.split("@")[1] for s in scenes}):
        extra = ["--sanitize"] if env in ("sunrise", "forest") else []
        subprocess.run([str(build / "bin/latlong2cube"), str(envs[env]), "-o", str(Path(tmp) / f"{env}.exr"),
                        "--face-size", str(face), *extra], check=True, env=data, capture_output=True)
    for scene in scenes:
        ref, _ = render(tmp, scene, "--mode", "convolution")
        mask = ref[..., 3] > 0
        for mode in modes:
            err = {"random": [], "sobol": []}
            secs = {"random": [], "sobol": []}
            for seed in range(runs):
                for sampler in ("random", "sobol"):  # interleaved: load changes hit both alike
                    x, attrs = render(tmp, scene, "--mode", mode, "--sampler", sampler, "--samples", str(spp),
                                      "--seed", str(seed + 1))
                    err[sampler].append(rel_mse(x, ref, mask))
                    secs[sampler].append(float(attrs["brdfibl:renderSeconds"]))
            r = statistics.median(err["sobol"]) / statistics.median(err["random"])
            c = statistics.median(secs["sobol"]) / statistics.median(secs["random"])
            rows.append((scene, mode, r, c))
            print(f"{scene:28s} {mode:8s} {statistics.median(err['random']):14.4g} "
                  f"{statistics.median(err['sobol']):13.4g} {r:7.3f} {c:10.3f} {1 / (r * c):9.2f}", flush=True)

print("\n# per mode: median relMSE ratio sobol/random, scenes at <= 0.5x, worst, median cost ratio")
for mode in modes + ["all"]:
    sel = [row for row in rows if mode in ("all", row[1])]
    ratios = [row[2] for row in sel]
    costs = [row[3] for row in sel]
    good = sum(r <= 0.5 for r in ratios)
    print(f"{mode:8s} median {statistics.median(ratios):.3f}  <=0.5x {good}/{len(sel)}  worst {max(ratios):.3f}"
          f"  cost {statistics.median(costs):.3f}")

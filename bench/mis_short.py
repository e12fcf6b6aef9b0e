"""The body of bench/mis_short.sh (see there)."""
import os
import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent / "lib"))
from renders import environment_files, read_exr as read, run_tool  # noqa: E402

here = Path(__file__).resolve().parents[1]
build = Path(sys.argv[1]).resolve()
res, face, repeats = os.environ.get("RES", "128"), int(os.environ.get("FACE", 64)), int(os.environ.get("REPEATS", 5))
spps = [int(s) for s in os.environ.get("SPPS", "32 64 128 256").split()]
scenes = [s.split(":") for s in os.environ.get("SCENES", ";".join([
    "lambert@studio:lambert:studio", "lambert@sky-sun:lambert:sky-sun", "blinn-phong@studio:blinn_phong:studio",
    "ggx-0.05@sky-sun:ggx alpha=0.05:sky-sun", "ggx-0.3@forest:ggx alpha=0.3:forest",
    "disney@sunrise:disney:sunrise", "ward-aniso@studio:ward anisotropy=0.5:studio",
    "ggx-0.3@studio:ggx alpha=0.3:studio"])).split(";")]
variants = {"per-pixel": ["--mis-env-fraction", "per-pixel"], "half": ["--mis-env-fraction", "0.5"]}

with tempfile.TemporaryDirectory() as t:
    tmp = Path(t)
    maps = {env: environment_files(build, tmp, env, face) for _, _, env in scenes}

    def efficiency(brdf, env, args, spp):
        stem, *params = brdf.split()
        cube, cdf = maps[env]
        out = tmp / "r"
        run_tool(build, "brdf-render", here / f"brdfs/{stem}.brdf", *sum((["--param", p] for p in params), []),
                 "--ibl", cube, "--cdf", cdf, "--resolution", res, "--background", "transparent", "--variance",
                 "--quiet", "--export", out, "--mode", "mis", *args, "--samples", "16", "--passes", str(spp // 16),
                 quiet=True)
        x, attrs = read(f"{out}.exr")
        var, _ = read(f"{out}.variance.exr")
        mask = x[..., 3] > 0
        rel = float(np.mean(var[mask][:, :3] / (x[mask][:, :3] ** 2 + 0.01)))
        return 1 / (rel * float(attrs["brdfibl:renderSeconds"]))

    print(f"# bench/mis_short.sh: RES {res}, FACE {face}, {repeats} interleaved pairs; per-pixel's efficiency over "
          f"F = 1/2 at fixed spp, the probe counted")
    print("spp".ljust(6) + "".join(name.rjust(max(len(name) + 1, 8)) for name, _, _ in scenes) + "   least")
    for _, brdf, env in scenes:  # each program drawn once untimed (the driver's compile)
        for args in variants.values():
            efficiency(brdf, env, args, 16)
    for spp in spps:
        row = []
        for _, brdf, env in scenes:
            ratios = [efficiency(brdf, env, variants["per-pixel"], spp) / efficiency(brdf, env, variants["half"], spp)
                      for _ in range(repeats)]
            row.append(statistics.median(ratios))
        print(str(spp).ljust(6) + "".join(f"{r:.2f}".rjust(max(len(name) + 1, 8)) for r, (name, _, _) in
                                          zip(row, scenes)) + f"   {min(row):.2f}", flush=True)

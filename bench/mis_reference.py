"""The body of bench/mis_reference.sh (see there)."""
import csv
import os
import shlex
import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent / "lib"))
from renders import read_exr as read, rel_mse, run_tool  # noqa: E402

build, results = Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve()
here = Path(__file__).resolve().parents[1]
seeds, spp = int(os.environ.get("SEEDS", 12)), int(os.environ.get("SPP", 64))
techniques = dict(v.split("=", 1) for v in os.environ.get(
    "TECHNIQUES", "env-is=--mode env-is;brdf-is=--mode brdf-is;mis=--mode mis;"
                  "mis+per-pixel=--mode mis --mis-env-fraction per-pixel").split(";"))
scenes = os.environ.get("SCENES", "").split() or sorted(p.name for p in (results / "scenes").iterdir()
                                                        if (p / "ref.exr").exists())


brdf_of = {row["scene"]: row["brdf"] for row in csv.DictReader(open(results / "results.csv"))}


def scene_inputs(scene):
    """The scene's brdf (this tree's source: a run's compiled caches go stale with the shaders), environment
    files and render arguments, from the pipeline's records."""
    env = scene.split("@")[1]
    d = results / "scenes" / scene
    args = shlex.split((d / "scene.args").read_text().split("|")[0])
    brdf = here / "brdfs" / Path(brdf_of.get(scene, "none")).name
    return d, brdf if brdf.exists() else None, results / "envs" / f"{env}.cube.exr", results / "envs" / f"{env}.envcdf", args


print(f"# bench/mis_reference.sh: {results}, {seeds} seeds at {spp} spp (passes of 16); efficiency "
      f"1 / (mean relMSE against ref.exr x median render seconds), over the better single technique")
print("scene".ljust(34) + "best".ljust(9) + "".join(n.rjust(max(len(n) + 1, 9)) for n in techniques
                                                   if n not in ("env-is", "brdf-is")) + "   relMSE of each")
with tempfile.TemporaryDirectory() as t:
    out = Path(t) / "r"
    for scene in scenes:
        d, brdf, cube, cdf, args = scene_inputs(scene)
        if brdf is None or not cube.exists():
            print(scene.ljust(34) + "skipped (no brdf or environment in the results)")
            continue
        ref, _ = read(d / "ref.exr")
        mask = ref[..., 3] > 0
        eff, rel = {}, {}
        for name, mode in techniques.items():
            cdf_args = [] if "brdf-is" in mode else ["--cdf", cdf]
            common = [brdf, "--ibl", cube, *cdf_args, *args, *mode.split(), "--background", "transparent",
                      "--quiet", "--export", out]
            run_tool(build, "brdf-render", *common, "--samples", "1", "--passes", "1", quiet=True)  # the compile
            errors, seconds = [], []
            for seed in range(1, seeds + 1):
                run_tool(build, "brdf-render", *common, "--samples", "16", "--passes", str(max(1, spp // 16)),
                         "--seed", str(seed), quiet=True)
                x, attrs = read(f"{out}.exr")
                errors.append(rel_mse(x, ref, mask))
                seconds.append(float(attrs["brdfibl:renderSeconds"]))
            rel[name] = float(np.mean(errors))
            eff[name] = 1 / (rel[name] * statistics.median(seconds)) if rel[name] > 0 else float("inf")
        best = max(("env-is", "brdf-is"), key=lambda k: eff[k])
        others = [n for n in techniques if n not in ("env-is", "brdf-is")]
        print(scene.ljust(34) + best.ljust(9) + "".join(f"{eff[n] / eff[best]:.2f}".rjust(max(len(n) + 1, 9))
                                                         for n in others) +
              "   " + " ".join(f"{n} {rel[n]:.3g}" for n in techniques), flush=True)

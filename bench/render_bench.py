"""The body of bench/render.sh (see there). Prints one table per scene."""
import os
import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent / "lib"))
from renders import BLENDER_WORLDS, read_exr, run_tool  # noqa: E402

build, runs, budget, ref_spp = Path(sys.argv[1]).resolve(), int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
base = Path(sys.argv[5]).resolve() if len(sys.argv) > 5 and sys.argv[5] else None
here = Path(__file__).resolve().parents[1]
res = 256
scenes = {"courtyard": (BLENDER_WORLDS / "courtyard.exr", ["--sanitize"]), "sky-sun": (here / "envmaps/sky-sun.exr", [])}
chosen = os.environ.get("SCENES", "courtyard sky-sun").split()
# mode label -> brdf-render options; "base ..." rows run BASE_BUILD's brdf-render
modes = {"uniform": ["--mode", "uniform"], "env-is": ["--mode", "env-is"], "brdf-is": ["--mode", "brdf-is"],
         "mis": ["--mode", "mis"], "mis-auto": ["--mode", "mis", "--mis-env-fraction", "auto"],
         "mis-compensated": ["--mode", "mis"]}
singles = ["uniform", "env-is", "brdf-is"]
if base:
    modes.update({f"base {m}": modes[m] for m in ("uniform", "env-is", "brdf-is", "mis")})


def render(tmp, name, label, spp, seed, extra=()):
    out = Path(tmp) / name
    opts = modes[label]
    cdf = (["--cdf", tmp / ("comp.envcdf" if label == "mis-compensated" else "cube.envcdf")]
           if opts[1] in ("env-is", "mis") else [])
    run_tool(base if label.startswith("base ") else build, "brdf-render", here / "brdfs/ggx.brdf", "--param",
             "alpha=0.1", "--ibl", tmp / "cube.exr", *opts, *cdf, "--resolution", res, "--samples", spp, "--seed", seed,
             "--export", out, "--quiet", *extra)
    return read_exr(f"{out}.exr")


x = ((np.arange(res) + 0.5) / res * 2 - 1) * 1.1
xx, yy = np.meshgrid(x, x)
mask = xx * xx + yy * yy < 1
objects = int(mask.sum())
med = statistics.median

for scene in chosen:
    hdri, conv = scenes[scene]
    if not hdri.exists():
        print(f"{scene}: {hdri} missing, skipped")
        continue
    with tempfile.TemporaryDirectory() as t:
        tmp = Path(t)
        run_tool(build, "latlong2cube", hdri, "-o", tmp / "cube.exr", *conv, quiet=True)
        for name, extra in (("cube", []), ("comp", ["--mis-compensation"])):
            run_tool(build, "envcdf", "build", tmp / "cube.exr", "-o", tmp / f"{name}.envcdf", *extra, quiet=True)
        ref, ref_attrs = render(tmp, "ref", "mis", ref_spp, 12345, ["--variance"])
        ref_var, _ = read_exr(tmp / "ref.variance.exr")
        y = ref[mask][:, :3]
        # The reference's own noise adds its variance to every mode's MSE: taken out.
        ref_rel = float(np.mean(ref_var[mask][:, :3] / (y * y + 0.01)))
        # spp per mode for the fixed time: from a 256-spp calibration render
        spp = {}
        for label in modes:
            _, a = render(tmp, "cal", label, 256, 1)
            spp[label] = max(16, int(budget * objects * 256 / float(a["brdfibl:renderSeconds"]) / objects) // 16 * 16)
        rate, rel, secs, eff, frac = ({m: [] for m in modes} for _ in range(5))
        for r in range(runs):  # interleaved: a change of load hits every mode alike
            for label in modes:
                img, a = render(tmp, "fixed", label, spp[label], 777 + r)
                s = float(a["brdfibl:renderSeconds"])
                xm = img[mask][:, :3]
                e = max(float(np.mean((xm - y) ** 2 / (y * y + 0.01))) - ref_rel, 1e-30)
                rate[label].append(objects * spp[label] / s)
                rel[label].append(e)
                secs[label].append(s)
                eff[label].append(1 / (e * s))
                frac[label].append(float(a.get("brdfibl:misEnvFraction", "nan")))
        print(f"\n{scene}: GGX alpha 0.1, sphere {res}x{res}, {hdri.name}; {ref_attrs.get('brdfibl:glRenderer', '?')};"
              f" reference mis {ref_spp} spp (its relMSE {ref_rel:.2e} subtracted); fixed time {budget} s;"
              f" medians of {runs} interleaved runs")
        print(f"{'mode':16s} {'M samples/s':>11s} {'spp':>6s} {'seconds':>8s} {'relMSE':>10s} {'efficiency':>10s}"
              f" {'env F':>6s}")
        for label in modes:
            print(f"{label:16s} {med(rate[label]) / 1e6:11.2f} {spp[label]:6d} {med(secs[label]):8.3f}"
                  f" {med(rel[label]):10.3e} {med(eff[label]):10.1f} {med(frac[label]):6.3g}")
        cost = med([e / m for e, m in zip(rate["env-is"], rate["mis"])])
        print(f"mis cost per sample / env-is's: {cost:.2f}x (goal < 1.3; median of per-run ratios)"
              f"; mis-auto: {med([e / m for e, m in zip(rate['env-is'], rate['mis-auto'])]):.2f}x")
        best = max(singles, key=lambda m: med(eff[m]))
        for label in ("mis", "mis-auto", "mis-compensated"):
            print(f"{label} efficiency / best single technique ({best}): {med(eff[label]) / med(eff[best]):.2f}"
                  f" (goal >= 0.9)")
        print(f"env-is: {med(rate['env-is']) / 1e6:.1f} M samples/s (goal >= 150)")
        if base:
            for m in ("uniform", "env-is", "brdf-is", "mis"):
                print(f"{m}: {med(rate[m]) / med(rate['base ' + m]):.2f}x the samples/s of the base build,"
                      f" {med(eff[m]) / med(eff['base ' + m]):.2f}x its efficiency")

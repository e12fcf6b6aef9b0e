"""The body of bench/mis.sh (see there)."""
import os
import re
import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent / "lib"))
from renders import BLENDER_WORLDS as worlds, read_exr as read, run_tool  # noqa: E402

build = Path(sys.argv[1]).resolve()
here = Path(__file__).resolve().parents[1]
res, face, repeats = (int(os.environ.get(k, d)) for k, d in (("RES", 64), ("FACE", 64), ("REPEATS", 3)))
budget = float(os.environ.get("T", "0.5"))
# name: brdf-render's mis options ("best single" compares env-is and brdf-is).
variants = dict(v.split("=", 1) for v in os.environ.get(
    "VARIANTS", "mis=--mis-env-fraction 0.5;mis+auto=--mis-env-fraction auto;"
                "mis+per-pixel=--mis-env-fraction per-pixel;"
                "mis+optimal=--mis-env-fraction 0.5 --mis-heuristic optimal;"
                "mis+per-pixel+optimal=--mis-env-fraction per-pixel --mis-heuristic optimal").split(";"))


def scenes_mk():
    """pipeline/scenes.mk's simple assignments (NAME := value), with $(if $(wildcard ...)) resolved."""
    text = (here / "pipeline/scenes.mk").read_text().replace("\\\n", " ")
    defs = {}
    for line in text.splitlines():
        m = re.match(r"^([\w.\-]+)\s*:=\s*(.*)$", line)
        if m:
            defs[m.group(1)] = m.group(2).strip()
    blender = (worlds / "sunrise.exr").exists()
    def expand(v):
        v = re.sub(r"\$\(if \$\(wildcard \$\(\w+\)/[\w.]+\),([^)]*)\)", lambda m: m.group(1) if blender else "", v)
        return re.sub(r"\$\((\w+)\)", lambda m: defs.get(m.group(1), ""), v)
    mats, envs = expand(defs["DEFAULT_MATERIALS"]).split(), expand(defs["DEFAULT_ENVS"]).split()
    matrices = {"default": [f"{m}@{e}@front" for m in mats for e in envs], "stiff": defs["scenes.stiff"].split()}
    return defs, matrices


defs, matrices = scenes_mk()
scenes = []
for s in os.environ.get("SCENES", "default stiff").split():
    scenes += matrices.get(s, [s])
scenes = [s for s in scenes if defs.get(f"env.{s.split('@')[1]}") != "directional"]


def run(*cmd):
    run_tool(build, cmd[0], *cmd[1:], quiet=True)


def environment(tmp, env):
    cube, cdf = tmp / f"{env}.cube.exr", tmp / f"{env}.envcdf"
    if cube.exists():
        return cube, cdf
    kind = defs[f"env.{env}"]
    src = {"shipped": here / f"envmaps/{env}.exr", "blender": worlds / f"{env}.exr"}.get(kind, tmp / f"{env}.src.exr")
    if kind == "generated":
        run("envmap-gen", *defs[f"gen.{env}"].split(), "-o", src)
    run("latlong2cube", *(["--sanitize"] if kind == "blender" else []), "--face-size", face, src, "-o", cube)
    run("envcdf", "build", cube, "-o", cdf)
    return cube, cdf


def render(tmp, scene, mode_args, extra):
    material, env, view = scene.split("@")
    stem, *params = defs[f"material.{material}"].split()
    cube, cdf = environment(tmp, env)
    scale = int(defs.get(f"res.{view}", 128)) / 128
    out = tmp / "r"
    uses_cdf = "brdf-is" not in mode_args
    run("brdf-render", here / f"brdfs/{stem}.brdf", "--ibl", cube, *(["--cdf", cdf] if uses_cdf else []),
        "--resolution",
        max(8, int(res * scale)), "--background", "transparent", "--variance", "--quiet", "--export", out,
        *sum((["--param", p] for p in params), []), *defs.get(f"view.{view}", "").split(), *mode_args, *extra)
    x, attrs = read(f"{out}.exr")
    var, _ = read(f"{out}.variance.exr")
    mask = x[..., 3] > 0
    rel = float(np.mean(var[mask][:, :3] / (x[mask][:, :3] ** 2 + 0.01))) if mask.any() else 0.0
    return rel, float(attrs["brdfibl:renderSeconds"]), float(attrs.get("brdfibl:misProbeSeconds", 0))


techniques = {"env-is": ["--mode", "env-is"], "brdf-is": ["--mode", "brdf-is"]}
techniques.update({k: ["--mode", "mis", *v.split()] for k, v in variants.items()})
timed = ["--samples", "16", "--passes", "1000000", "--time-budget", str(budget)]
with tempfile.TemporaryDirectory() as t:
    tmp = Path(t)
    names = list(variants)
    print(f"# bench/mis.sh: RES {res}, FACE {face}, T {budget} s, {repeats} repeats; efficiency over the best single "
          f"technique (env-is, brdf-is); mis's default for these renders (two-sample, random, a budget of "
          f"16-spp passes) is per-pixel (docs/mis.md)")
    print("scene".ljust(34) + "best".ljust(9) + "".join(n.rjust(max(len(n) + 1, 8)) for n in names))
    ratios = {n: {} for n in names}
    for scene in scenes:
        eff = {k: [] for k in techniques}
        # A first render of each program untimed: a shader the driver has not compiled yet (llvmpipe
        # compiles at the first draw; Mesa's disk cache keeps it after) would cost that inside the budget.
        for k, args in techniques.items():
            render(tmp, scene, args, ["--samples", "1", "--passes", "1"])
        for _ in range(repeats):
            for k, args in techniques.items():
                rel, seconds, _ = render(tmp, scene, args, timed)
                eff[k].append(1 / (rel * seconds) if rel > 0 else float("inf"))
        med = {k: statistics.median(v) for k, v in eff.items()}
        best = max(("env-is", "brdf-is"), key=lambda k: med[k])
        if not np.isfinite(med[best]):
            print(scene.ljust(34) + "exact")
            continue
        for n in names:
            ratios[n][scene] = med[n] / med[best]
        print(scene.ljust(34) + best.ljust(9) + "".join(f"{ratios[n][scene]:.2f}".rjust(max(len(n) + 1, 8))
                                                          for n in names))
    both = [s for s in ratios[names[0]] if s.split("@")[1] in ("sky-sun", "sunrise") and
            s.split("@")[0] in ("ggx-0.3", "ggx-0.05", "blinn-phong", "ward-aniso", "disney") and s.endswith("@front")]
    print("\n# per variant: scenes within 10% of the best single technique, worst ratio; on the glossy sky-sun and "
          "sunrise scenes (both techniques matter) the median and least ratio")
    for n in names:
        r = ratios[n]
        within = sum(v >= 0.9 for v in r.values())
        worst = min(r, key=r.get)
        bv = [r[s] for s in both]
        print(f"{n:24s} within 10%: {within}/{len(r)}  worst {r[worst]:.2f} ({worst})  both-matter median "
              f"{statistics.median(bv):.2f} least {min(bv):.2f}" if bv else f"{n:24s} within 10%: {within}/{len(r)}")
    # The probes' share of a 256-spp render (16 passes of 16), median over the default matrix's scenes.
    print("\n# probe seconds / render seconds at 256 spp (median, max over scenes)")
    for n in names:
        shares = []
        for scene in [s for s in scenes if s in matrices["default"]][:8]:
            _, seconds, probe = render(tmp, scene, techniques[n], ["--samples", "16", "--passes", "16"])
            shares.append(probe / seconds)
        if any(shares):
            print(f"{n:24s} median {statistics.median(shares):.3f} max {max(shares):.3f}")

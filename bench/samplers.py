"""The body of bench/samplers.sh (see there). Prints one row per scene and mode, the cost per
sample per mode, then the goals' figures."""
import os
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "lib"))
from renders import BLENDER_WORLDS, read_exr, rel_mse, run_tool  # noqa: E402

build = Path(sys.argv[1]).resolve()
here = Path(__file__).resolve().parents[1]
res, spp, runs, face, cost_res, cost_passes = (int(os.environ.get(k, d)) for k, d in
                                               (("RES", 48), ("SPP", 256), ("RUNS", 3), ("FACE", 64),
                                                ("COST_RES", 128), ("COST_PASSES", 6)))
worlds = BLENDER_WORLDS
materials = {"lambert": ("lambert", []), "blinn-phong": ("blinn_phong", []),
             "ward-aniso": ("ward", ["alpha=0.15", "anisotropy=0.8"]), "ggx-0.3": ("ggx", ["alpha=0.3"]),
             "ggx-0.05": ("ggx", ["alpha=0.05"]), "disney": ("disney", [])}
envs = {"sky-sun": here / "envmaps/sky-sun.exr", "studio": here / "envmaps/studio.exr",
        "sunrise": worlds / "sunrise.exr", "forest": worlds / "forest.exr"}
envs = {k: v for k, v in envs.items() if v.exists()}
scenes = os.environ.get("SCENES", " ".join(f"{m}@{e}" for m in materials for e in envs)).split()
cost_scenes = os.environ.get("COST_SCENES", "lambert@studio ggx-0.3@sky-sun").split()
modes = os.environ.get("MODES", "uniform env-is brdf-is mis").split()


def render(tmp, scene, size, *args):
    material, env = scene.split("@")
    stem, params = materials[material]
    out = Path(tmp) / "x"
    run_tool(build, "brdf-render", here / f"brdfs/{stem}.brdf", "--ibl", Path(tmp) / f"{env}.exr", "--resolution", size,
             "--background", "transparent", "--export", out, "--quiet", *sum((["--param", p] for p in params), []),
             *args)
    return read_exr(f"{out}.exr")


def pass_seconds(tmp, scene, mode, sampler, seed):
    """The least duration of passes 2 .. COST_PASSES (the first also compiles the shader), from the
    error log: a pass of tens of milliseconds only ever gains time from the load, so the least of
    several is the closest to its cost (a median of two moved by 20% from run to run at load 6-9)."""
    log = Path(tmp) / "log.csv"
    render(tmp, scene, cost_res, "--mode", mode, "--sampler", sampler, "--samples", str(spp), "--passes",
           str(cost_passes), "--seed", str(seed), "--reference", str(Path(tmp) / "cost-ref.exr"), "--error-log", str(log))
    rows = [r.split(",") for r in log.read_text().splitlines()[1:]]
    assert rows[-1][6] == sampler, rows[-1]
    t = [float(r[2]) for r in rows]
    return min(b - a for a, b in zip(t, t[1:]))


print(f"# bench/samplers.sh: relMSE at {res}x{res}, {spp} spp, median of {runs} seeds; cost at {cost_res}x{cost_res}, "
      f"{spp} spp per pass, least of passes 2..{cost_passes}, median of {runs} runs; cube face {face}; build {build}")
ratios = []
cost = {}
with tempfile.TemporaryDirectory() as tmp:
    for env in sorted({s.split("@")[1] for s in scenes + cost_scenes}):
        extra = ["--sanitize"] if env in ("sunrise", "forest") else []
        run_tool(build, "latlong2cube", envs[env], "-o", Path(tmp) / f"{env}.exr", "--face-size", face, *extra,
                 quiet=True)
    print(f"\n{'mode':8s} {'scene':20s} {'s/pass random':>13s} {'s/pass sobol':>12s} {'cost ratio':>10s}")
    for scene in cost_scenes:
        render(tmp, scene, cost_res, "--mode", "brdf-is", "--samples", "1")
        (Path(tmp) / "x.exr").rename(Path(tmp) / "cost-ref.exr")  # any image of the size: the log's reference
        for mode in modes:
            secs = {"random": [], "sobol": []}
            for seed in range(runs):
                for sampler in ("random", "sobol"):  # interleaved: load changes hit both alike
                    secs[sampler].append(pass_seconds(tmp, scene, mode, sampler, seed + 1))
            r, s = statistics.median(secs["random"]), statistics.median(secs["sobol"])
            cost.setdefault(mode, []).append(s / r)
            print(f"{mode:8s} {scene:20s} {r:13.4f} {s:12.4f} {s / r:10.3f}", flush=True)
    print(f"\n{'scene':22s} {'mode':8s} {'relMSE random':>14s} {'relMSE sobol':>13s} {'ratio':>7s}")
    for scene in scenes:
        ref, _ = render(tmp, scene, res, "--mode", "convolution")
        mask = ref[..., 3] > 0
        for mode in modes:
            err = {"random": [], "sobol": []}
            for seed in range(runs):
                for sampler in ("random", "sobol"):
                    x, _ = render(tmp, scene, res, "--mode", mode, "--sampler", sampler, "--samples", str(spp),
                                  "--seed", str(seed + 1))
                    err[sampler].append(rel_mse(x, ref, mask))
            r, s = statistics.median(err["random"]), statistics.median(err["sobol"])
            ratios.append((scene, mode, s / r, r))
            print(f"{scene:22s} {mode:8s} {r:14.4g} {s:13.4g} {s / r:7.3f}", flush=True)

# A scene whose random relMSE at SPP is above 0.1 has not converged: a mode that finds a
# small sun a few times in SPP samples, or not at all; its ratio over RUNS seeds is noise.
print("\n# goals: relMSE ratio <= 0.5 on >= 3/4 of the scenes, never > 1.1; cost <= 1.15")
print("# 'all': every scene; 'conv': scenes where random's relMSE <= 0.1")
for mode in modes + ["all"] + [f"{m} conv" for m in modes + ["all"]]:
    name, converged = mode.split()[0], mode.endswith("conv")
    sel = [r for (_, m, r, rr) in ratios if name in ("all", m) and (rr <= 0.1 or not converged)]
    c = [x for m, xs in cost.items() if name in ("all", m) for x in xs]
    good = sum(r <= 0.5 for r in sel)
    if not sel or not c:  # SCENES or COST_SCENES empty: one half of the bench only
        print(f"{mode:12s} " + (f"relMSE ratio median {statistics.median(sel):.3f}, <= 0.5x on {good}/{len(sel)}, "
                               f"worst {max(sel):.3f}" if sel else f"cost ratio median {statistics.median(c):.3f}, "
                               f"worst {max(c):.3f}"))
        continue
    print(f"{mode:12s} relMSE ratio median {statistics.median(sel):.3f}, <= 0.5x on {good}/{len(sel)}, "
          f"worst {max(sel):.3f}; cost ratio median {statistics.median(c):.3f}, worst {max(c):.3f}")

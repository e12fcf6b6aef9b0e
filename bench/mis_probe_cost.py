"""The body of bench/mis_probe_cost.sh (see there)."""
import os
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "lib"))
from renders import environment_files, read_exr as read, run_tool  # noqa: E402

here = Path(__file__).resolve().parents[1]
builds = [Path(b).resolve() for b in sys.argv[1:]]
runs, face = int(os.environ.get("RUNS", 5)), int(os.environ.get("FACE", 64))
resolutions = [int(r) for r in os.environ.get("RESOLUTIONS", "64 128").split()]
# name: brdf (stem and parameters), map, mis options
scenes = [s.split(":") for s in os.environ.get("SCENES", ";".join([
    "lambert@studio:lambert:studio:per-pixel", "lambert@sky-sun:lambert:sky-sun:per-pixel",
    "blinn-phong@studio:blinn_phong:studio:per-pixel", "ggx-0.05@sky-sun:ggx alpha=0.05:sky-sun:per-pixel",
    "ggx-0.3@sky-sun+optimal:ggx alpha=0.3:sky-sun:per-pixel optimal"])).split(";")]

with tempfile.TemporaryDirectory() as t:
    tmp = Path(t)
    maps = {env: environment_files(builds[0], tmp, env, face) for _, _, env, _ in scenes}
    print(f"# bench/mis_probe_cost.sh: mis's probe seconds over render seconds at 256 spp (16 passes of 16), "
          f"face {face}, medians of {runs} interleaved runs; builds: {' | '.join(map(str, builds))}")
    for res in resolutions:
        for name, brdf, env, options in scenes:
            stem, *params = brdf.split()
            allocation, *heuristic = options.split()
            cube, cdf = maps[env]
            cells = []
            rows = {b: [] for b in builds}
            for _ in range(runs):
                for b in builds:
                    run_tool(b, "brdf-render", here / f"brdfs/{stem}.brdf", *sum((["--param", p] for p in params), []),
                             "--ibl", cube, "--cdf", cdf, "--resolution", res, "--mode", "mis", "--mis-env-fraction",
                             allocation, *sum((["--mis-heuristic", h] for h in heuristic), []), "--samples", 16,
                             "--passes", 16, "--quiet", "--export", tmp / "r", quiet=True)
                    _, attrs = read(tmp / "r.exr")
                    rows[b].append((float(attrs["brdfibl:misProbeSeconds"]), float(attrs["brdfibl:renderSeconds"])))
            for b in builds:
                probe = statistics.median(p for p, _ in rows[b])
                share = statistics.median(p / r for p, r in rows[b])
                cells.append(f"probe {probe * 1e3:6.2f} ms share {share:.3f}")
            print(f"{res:4d} {name:24s} " + " | ".join(cells), flush=True)

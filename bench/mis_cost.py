"""The body of bench/mis_cost.sh (see there)."""
import os
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "lib"))
from renders import read_exr, run_tool  # noqa: E402

build = Path(sys.argv[1]).resolve()
here = Path(__file__).resolve().parents[1]
res, spp, runs = (int(os.environ.get(k, d)) for k, d in (("RES", 128), ("SPP", 256), ("RUNS", 5)))
brdfs = {"lambert": [], "ggx-0.1": ["--param", "alpha=0.1"], "ward": []}

with tempfile.TemporaryDirectory() as t:
    tmp = Path(t)
    cube, cdf = tmp / "studio.exr", tmp / "studio.envcdf"
    run_tool(build, "latlong2cube", here / "envmaps/studio.exr", "-o", cube)
    run_tool(build, "envcdf", "build", cube, "-o", cdf)
    ratios = []
    for name, params in brdfs.items():
        times = {0: [], 1: []}
        for _ in range(runs):
            for fraction in (0, 1):
                out = tmp / "r.exr"
                run_tool(build, "brdf-render", here / f"brdfs/{name.split('-')[0]}.brdf", *params, "--ibl", cube,
                         "--cdf", cdf, "--mode", "mis", "--mis-env-fraction", fraction, "--resolution", res,
                         "--samples", 16, "--passes", spp // 16, "--quiet", "--export", out)
                times[fraction].append(float(read_exr(out)[1]["brdfibl:renderSeconds"]))
        ratio = statistics.median(times[0]) / statistics.median(times[1])
        ratios.append(ratio)
        print(f"{name:10s} BRDF-only {statistics.median(times[0]):.3f} s, environment-only "
              f"{statistics.median(times[1]):.3f} s: ratio {ratio:.2f}")
    print(f"--mis-cost {statistics.median(ratios):.2g}")

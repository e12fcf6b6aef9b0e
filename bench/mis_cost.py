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
# The programs timed, each at 16 samples per pass: mis at its two ends (all BRDF samples, all
# environment samples) and the single techniques' own programs, which per-pixel mis renders
# with when every pixel takes one technique.
programs = {"mis F=0": ["--mode", "mis", "--mis-env-fraction", "0"],
            "mis F=1": ["--mode", "mis", "--mis-env-fraction", "1"],
            "env-is": ["--mode", "env-is"], "brdf-is": ["--mode", "brdf-is"]}

with tempfile.TemporaryDirectory() as t:
    tmp = Path(t)
    cube, cdf = tmp / "studio.exr", tmp / "studio.envcdf"
    run_tool(build, "latlong2cube", here / "envmaps/studio.exr", "-o", cube)
    run_tool(build, "envcdf", "build", cube, "-o", cdf)
    ratios = {"brdf": [], "env-is": [], "brdf-is": []}
    print(f"# bench/mis_cost.sh: RES {res}, {spp} spp in passes of 16, studio map, medians of {runs} runs (s)")
    print("brdf".ljust(10) + "".join(p.rjust(10) for p in programs))
    for name, params in brdfs.items():
        times = {p: [] for p in programs}
        for _ in range(runs):
            for p, args in programs.items():  # interleaved: load drifts alike over the programs
                out = tmp / "r.exr"
                run_tool(build, "brdf-render", here / f"brdfs/{name.split('-')[0]}.brdf", *params, "--ibl", cube,
                         *(["--cdf", cdf] if p != "brdf-is" else []), *args, "--resolution", res,
                         "--samples", 16, "--passes", spp // 16, "--quiet", "--export", out)
                times[p].append(float(read_exr(out)[1]["brdfibl:renderSeconds"]))
        med = {p: statistics.median(v) for p, v in times.items()}
        print(name.ljust(10) + "".join(f"{med[p]:.4f}".rjust(10) for p in programs))
        unit = med["mis F=1"]
        ratios["brdf"].append(med["mis F=0"] / unit)
        ratios["env-is"].append(med["env-is"] / unit)
        ratios["brdf-is"].append(med["brdf-is"] / unit)
    model = ",".join(f"{k}={statistics.median(v):.2g}" for k, v in ratios.items())
    print(f"# in environment samples of mis (the median over BRDFs); for calibration/mis-cost.txt or --mis-cost:")
    print(f"--mis-cost {model}")

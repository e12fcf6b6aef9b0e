"""The body of bench/render_ceiling.sh (see there). Prints one table."""
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

build, runs, spp = Path(sys.argv[1]).resolve(), int(sys.argv[2]), int(sys.argv[3])
base = Path(sys.argv[4]).resolve() if len(sys.argv) > 4 and sys.argv[4] else None
here = Path(__file__).resolve().parents[1]
hdri = Path("/usr/share/blender/datafiles/studiolights/world/courtyard.exr")
ladder = here / "shaders/bench/ceiling"
# (row, mode run, replacement for that mode's shader or None, extra options, build)
rows = [("1 loop + pcg4d hash", "uniform", "1-hash.frag", []),
        ("2 + cube fetch", "uniform", "2-cube.frag", []),
        ("3 GGX sample + cube fetch", "uniform", "3-ggx-cube.frag", []),
        ("4 alias-table texel + cube", "env-is", "4-env-texel.frag", []),
        ("4L sample-list entry, not 4's table+cube", "env-is", "4l-env-list.frag", []),
        ("5 + inside texel, pdf", "env-is", "5-env-sample.frag", []),
        ("6 + BRDF x cos (no bookkeeping)", "env-is", "6-env-brdf.frag", []),
        ("7 env-is as shipped (sample list)", "env-is", None, []),
        ("  env-is, list M = 65536", "env-is", None, ["--env-list-size", "65536"]),
        ("  env-is, 8 passes x spp/8", "env-is", None, ["passes8"]),
        ("  brdf-is", "brdf-is", None, []),
        ("  mis (F = 1/2)", "mis", None, []),
        ("  mis --mis-sampling one-sample", "mis", None, ["--mis-sampling", "one-sample"]),
        ("  mis F = 1, 1 spp x 64 passes", "mis", None, ["--mis-env-fraction", "1", "draws"]),
        ("  env-is, 1 spp x 64 passes", "env-is", None, ["draws"])]
builds = [("", build)] + ([("base ", base)] if base else [])
if base:
    rows += [("base " + r[0].strip().replace(" (sample list)", ""), r[1], None, r[3]) for r in rows
             if r[2] is None and "--mis-env-fraction" not in r[3] and "--env-list-size" not in r[3]]


def data_dir(tmp, name, mode, shader):
    d = Path(tmp) / name
    d.mkdir()
    for sub in ("brdfs", "envmaps"):
        os.symlink(here / sub, d / sub)
    shutil.copytree(here / "shaders", d / "shaders")
    if shader:
        shutil.copy(ladder / shader, d / "shaders/render" / f"{mode}.frag")
    return d


def rate(tmp, row, d, seed):
    name, mode, _, extra = row
    b = base if name.startswith("base ") else build
    n, passes = spp, 1
    if "passes8" in extra:
        n, passes = spp // 8, 8
    if "draws" in extra:
        n, passes = 1, 64
    opts = [e for e in extra if e not in ("passes8", "draws")]
    cdf = ["--cdf", str(tmp / "cube.envcdf")] if mode in ("env-is", "mis") else []
    stats = tmp / "s.json"
    env = dict(os.environ, BRDFIBL_DATA_DIR=str(d) if d else os.environ["BRDFIBL_DATA_DIR"])
    if name.startswith("base "):
        env["BRDFIBL_DATA_DIR"] = str(base / "share/brdf-ibl")
    subprocess.run([str(b / "bin/brdf-render"), str(here / "brdfs/ggx.brdf"), "--param", "alpha=0.1", "--ibl",
                    str(tmp / "cube.exr"), *cdf, "--mode", mode, "--resolution", "256", "--samples", str(n),
                    "--passes", str(passes), "--seed", str(seed), "--export", str(tmp / "o.exr"), "--quiet",
                    "--stats", str(stats), *opts], check=True, env=env)
    s = json.loads(stats.read_text())[0]
    return s["object_samples_per_second"] / 1e6


with tempfile.TemporaryDirectory() as t:
    tmp = Path(t)
    subprocess.run([str(build / "bin/latlong2cube"), str(hdri), "-o", str(tmp / "cube.exr"), "--sanitize"],
                   check=True, capture_output=True)
    subprocess.run([str(build / "bin/envcdf"), "build", str(tmp / "cube.exr"), "-o", str(tmp / "cube.envcdf")],
                   check=True, capture_output=True)
    dirs = [data_dir(tmp, f"d{k}", r[1], r[2]) if r[2] else None for k, r in enumerate(rows)]
    rates = {r[0]: [] for r in rows}
    for run in range(runs):  # interleaved: a load change hits every row alike
        for r, d in zip(rows, dirs):
            rates[r[0]].append(rate(tmp, r, d, run + 1))
    print(f"GGX alpha 0.1, sphere 256x256, {hdri.name}, {spp} spp in one draw unless said; median of {runs}"
          f" interleaved runs; M object samples per second (brdfibl:renderSeconds)")
    ref = statistics.median(rates["3 GGX sample + cube fetch"])
    print(f"{'step':42s} {'M samples/s':>11s} {'min':>7s} {'max':>7s} {'vs step 3':>9s}")
    for r in rows:
        v = rates[r[0]]
        m = statistics.median(v)
        print(f"{r[0]:42s} {m:11.1f} {min(v):7.1f} {max(v):7.1f} {m / ref:9.2f}")

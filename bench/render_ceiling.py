"""The body of bench/render_ceiling.sh (see there). Prints one table."""
import json
import os
import resource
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
# mis's BRDF technique taken apart: (row, replaced text of the shipped render/mis.frag, replacement).
# Each keeps the rest of mis as shipped (F = 1/2); the estimators these give are not mis's.
MIS_FETCH = "  vec4 t = textureLod(ibl_uEnvCube, m, 0.0);"
MIS_SAMPLE = "  vec3 L = sampleBRDF(ibl_unit2(ibl_randomBlock(key, 2u)), s.V, s.N, s.X, s.Y, pb);"
MIS_KEY = "ibl_brdfTechnique(ibl_key(uint(i)), s, acc);"
mis_patches = [
    ("  mis, no BRDF-sample cube fetch", [(MIS_FETCH, "  vec4 t = vec4(abs(m), 1e-6);")]),
    ("  mis, no fetch, no sampleBRDF", [(MIS_FETCH, "  vec4 t = vec4(abs(m), 1e-6);"),
                                        (MIS_SAMPLE, "  vec2 u = ibl_unit2(ibl_randomBlock(key, 2u));\n"
                                         "  vec3 L = normalize(s.N + 0.1 * vec3(u - 0.5, 0.0));\n  pb = 1.0 + u.x;")]),
    ("  mis, no fetch, no sample hash", [(MIS_FETCH, "  vec4 t = vec4(abs(m), 1e-6);"),
                                         (MIS_SAMPLE, "  vec3 L = sampleBRDF(vec2(ibl_unitFloat(key.z * 2654435761u), "
                                          "ibl_unitFloat(key.z * 0x9e3779b9u + key.x * 0x85ebca6bu)), s.V, s.N, s.X, s.Y, pb);")]),
    ("  mis, no second BRDF evaluation", [("  return ibl_finite(BRDF(L, s.V, s.N, s.X, s.Y) * t.rgb",
                                           "  return ibl_finite(vec3(pb) * t.rgb")]),
    ("  mis, no pdfBRDF in the env technique", [("ibl_uBrdfShare * pdfBRDF(e.L, s.V, s.N, s.X, s.Y) : 0.0",
                                                 "ibl_uBrdfShare * e.L.x : 0.0")]),
    ("  mis, no locations 2/3 written", [("  ibl_outEnvSum = envSum;\n  ibl_outBrdfSquares = vec4(brdfSquares, 0.0);\n",
                                          "")]),
    ("  mis, BRDF point shared by 2x2 pixels", [(MIS_KEY, "ibl_brdfTechnique(uvec4((uint(gl_FragCoord.y) >> 1u) * 65536u + "
                                                 "(uint(gl_FragCoord.x) >> 1u), ibl_uPass, uint(i), ibl_uSeed), s, acc);")]),
    ("  mis, BRDF point shared by 4x4 pixels", [(MIS_KEY, "ibl_brdfTechnique(uvec4((uint(gl_FragCoord.y) >> 2u) * 65536u + "
                                                 "(uint(gl_FragCoord.x) >> 2u), ibl_uPass, uint(i), ibl_uSeed), s, acc);")]),
    ("  mis, BRDF point shared by every pixel", [(MIS_KEY, "ibl_brdfTechnique(uvec4(0u, ibl_uPass, uint(i), ibl_uSeed), s, acc);")]),
]
rows += [("  mis F = 1 (env technique only)", "mis", None, ["--mis-env-fraction", "1"]),
         ("  mis F = 0 (BRDF technique only)", "mis", None, ["--mis-env-fraction", "0"])]
rows += [(name, "mis", patch, []) for name, patch in mis_patches]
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
    target = d / "shaders/render" / f"{mode}.frag"
    if isinstance(shader, list):  # patches of the shipped shader
        text = target.read_text()
        for old, new in shader:
            if old not in text:
                sys.exit(f"bench: render/{mode}.frag no longer contains {old!r}")
            text = text.replace(old, new)
        target.write_text(text)
    elif shader:
        shutil.copy(ladder / shader, target)
    return d


def cpu_seconds(run):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    run()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime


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

    def render(samples, passes):
        subprocess.run([str(b / "bin/brdf-render"), str(here / "brdfs/ggx.brdf"), "--param", "alpha=0.1", "--ibl",
                        str(tmp / "cube.exr"), *cdf, "--mode", mode, "--resolution", "256", "--samples", str(samples),
                        "--passes", str(passes), "--seed", str(seed), "--export", str(tmp / "o.exr"), "--quiet",
                        "--stats", str(stats), *opts], check=True, env=env)

    # CPU ns per sample: CPU seconds of the row less those of an eighth of its samples per pixel
    # (start-up, loading, compiling cancel); 1 spp rows: an eighth of the passes.
    low_n, low_passes = (n // 8, passes) if n >= 8 else (n, passes // 8)
    low = cpu_seconds(lambda: render(low_n, low_passes))
    high = cpu_seconds(lambda: render(n, passes))
    s = json.loads(stats.read_text())[0]
    extra_samples = s["object_pixels"] * (n * passes - low_n * low_passes)
    return s["object_samples_per_second"] / 1e6, (high - low) / extra_samples * 1e9 if extra_samples else float("nan")


with tempfile.TemporaryDirectory() as t:
    tmp = Path(t)
    subprocess.run([str(build / "bin/latlong2cube"), str(hdri), "-o", str(tmp / "cube.exr"), "--sanitize"],
                   check=True, capture_output=True)
    subprocess.run([str(build / "bin/envcdf"), "build", str(tmp / "cube.exr"), "-o", str(tmp / "cube.envcdf")],
                   check=True, capture_output=True)
    dirs = [data_dir(tmp, f"d{k}", r[1], r[2]) if r[2] else None for k, r in enumerate(rows)]
    rates = {r[0]: [] for r in rows}
    cpu = {r[0]: [] for r in rows}
    for run in range(runs):  # interleaved: a load change hits every row alike
        for r, d in zip(rows, dirs):
            m, c = rate(tmp, r, d, run + 1)
            rates[r[0]].append(m)
            cpu[r[0]].append(c)
    print(f"GGX alpha 0.1, sphere 256x256, {hdri.name}, {spp} spp in one draw unless said; median of {runs}"
          f" interleaved runs; M object samples per second (brdfibl:renderSeconds)")
    ref = statistics.median(rates["3 GGX sample + cube fetch"])
    print("CPU ns/sample: CPU seconds of all the process's threads at spp less those at spp/8, per extra sample"
          " (less sensitive to other jobs than the wall-clock rate; 1 spp rows: per pass of 1 spp)")
    env_cpu = statistics.median(cpu["7 env-is as shipped (sample list)"])
    print(f"{'step':42s} {'M samples/s':>11s} {'min':>7s} {'max':>7s} {'vs step 3':>9s} {'CPU ns':>7s} {'/env-is':>7s}")
    for r in rows:
        v = rates[r[0]]
        m = statistics.median(v)
        c = statistics.median(cpu[r[0]])
        print(f"{r[0]:42s} {m:11.1f} {min(v):7.1f} {max(v):7.1f} {m / ref:9.2f} {c:7.2f} {c / env_cpu:7.2f}")

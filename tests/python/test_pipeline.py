"""Makefile.pipeline: the smoke matrix produces a consistent CSV, plots, contact
sheets and report; its numbers are imgdiff's; Make's dependencies re-render only
what changed; and a failed render leaves no result behind."""
import base64
import csv
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import BIN_DIR, SOURCE_DIR, read_exr, run, scaled

MAKE = ["make", "--no-print-directory", "-f", str(SOURCE_DIR / "Makefile.pipeline"), "-C", str(SOURCE_DIR)]


def make(*args, check=True, env=None):
    """Makefile.pipeline on the test build's tools as they are (REBUILD=no: a test
    never rebuilds the tools other tests are running), unless args say otherwise."""
    proc = subprocess.run(MAKE + [f"BIN={BIN_DIR}", "REBUILD=no", *map(str, args)], capture_output=True, text=True,
                          timeout=scaled(900), env=env)
    if check and proc.returncode != 0:
        raise AssertionError(f"make {' '.join(map(str, args))} exited {proc.returncode}:\n{proc.stdout}\n{proc.stderr}")
    return proc


def planned(proc):
    """The commands of a make -n, less the tool stamps' steps (they run on every make)."""
    return [line for line in proc.stdout.splitlines() if "tool-stamp.sh" not in line]


SMOKE_ARGS = ["SCENES=smoke", "RES=32", "FACE=16", "SPP=4 16 64 256", "TIMES=0.2", "CHECK_SPP=1024"]


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    """One smoke run, on a private copy of the BRDF folder (so a test may touch it)."""
    root = tmp_path_factory.mktemp("pipeline")
    brdfs = root / "brdfs"
    shutil.copytree(SOURCE_DIR / "brdfs", brdfs)
    out = root / "out"
    proc = make("smoke", f"OUT={out}", f"BRDF_DIR={brdfs}", "-j2")
    return {"root": root, "brdfs": brdfs, "out": out / "smoke", "stdout": proc.stdout}


def rows_of(smoke):
    with open(smoke["out"] / "results.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_smoke_outputs_are_complete_and_consistent(smoke):
    out = smoke["out"]
    rows = rows_of(smoke)
    scenes = {r["scene"] for r in rows}
    assert scenes == {"lambert@studio@front", "ggx-0.3@studio@front"}
    assert len(rows) == 2 * 4 * 5
    for scene in scenes:
        for name in [f"plots/{scene}.png", f"sheets/{scene}.png"]:
            assert (out / name).stat().st_size > 1000, name
    # The HTML embeds every plot and sheet: each <img> holds its PNG's bytes.
    html = (out / "report.html").read_text()
    images = re.findall(r"<img src='data:image/png;base64,([^']*)' alt='[^']*' title='([^']*)'", html)
    assert sorted(name for _, name in images) == sorted(f"{kind}/{scene}.png" for kind in ("plots", "sheets")
                                                         for scene in scenes), html[:2000]
    for data, name in images:
        assert base64.b64decode(data) == (out / name).read_bytes(), name
    assert "<img src='" not in re.sub(r"<img src='data:", "", html)
    report = (out / "report.md").read_text()
    assert "Cost per sample of mis over env-is" in report and "time to relMSE 0.001" in report
    # It opens with the scenes x modes table; its inline code is HTML code; the run
    # ends by saying where the report is, then its three-line summary.
    assert html.index("<table id='overview'>") < html.index("<h2>Flags</h2>") < html.index("<table>")
    assert "BRDF <code>lambert.brdf</code>" in html and "`" not in re.sub(r"<img [^>]*>", "", html)
    summary = (out / "summary.txt").read_text().splitlines()
    assert len(summary) == 3 and summary[0].startswith("Most efficient mode of 2 scenes: "), summary
    tail = smoke["stdout"].splitlines()
    report_line = next(i for i, line in enumerate(tail) if line.startswith("Report: "))
    assert tail[report_line] == f"Report: {out / 'report.html'} (and report.md beside it)"
    assert tail[report_line + 1:report_line + 4] == summary
    # The CSV keeps the raw clock beside the robust time axis of the plots and the report.
    assert all(float(r["render_seconds"]) > 0 and float(r["modelled_seconds"]) > 0 for r in rows)
    # Every row's budget and metadata agree, and the reference is the convolution.
    for r in rows:
        assert r["renderer"], r
        assert int(r["nan_count"]) == 0
    ref_stats = json.loads((out / "scenes" / "lambert@studio@front" / "ref.stats.json").read_text())
    assert ref_stats[0]["mode"] == "convolution"


def test_csv_relmse_is_imgdiffs(smoke):
    rows = rows_of(smoke)
    for r in [rows[0], rows[-7]]:
        ref = Path(r["file"]).parent / "ref.exr"
        proc = run("imgdiff", r["file"], ref, "--mask", "alpha", "--json", check=False)
        assert proc.returncode in (0, 1, 2), proc.stderr
        by_hand = json.loads(proc.stdout)["overall"]["relmse"]
        assert float(r["relmse"]) == pytest.approx(by_hand, rel=1e-6), r["file"]
        assert float(r["relmse"]) > 0


def test_touching_one_brdf_remakes_only_its_renders(smoke):
    brdf = smoke["brdfs"] / "ggx.brdf"
    os.utime(brdf)
    proc = make("-n", "report", *SMOKE_ARGS, f"OUT={smoke['out']}", f"BRDF_DIR={smoke['brdfs']}")
    lines = planned(proc)
    renders = [line for line in lines if "brdf-render" in line]
    assert any("brdf-compile" in line and "ggx.brdf" in line for line in lines)
    assert len(renders) == 4 * 5 + 2, proc.stdout  # the ladder, the equal-time renders, the reference and its check
    assert all("ggx-0.3@studio@front" in line for line in renders)
    assert not any("latlong2cube" in line or "envcdf build" in line for line in lines)


def copy_of_smoke(smoke, root):
    """A copy of the smoke run's results (times kept, so Make sees them as it would
    the original), of its BRDFs (dated before them: another test touches one) and of
    the tools, for a test to change."""
    out, bin_dir, brdfs = root / "out", root / "bin", root / "brdfs"
    shutil.copytree(smoke["out"], out, copy_function=shutil.copy2)
    shutil.copytree(smoke["brdfs"], brdfs)
    for brdf in brdfs.iterdir():
        os.utime(brdf, (0, 0))
    bin_dir.mkdir()
    for tool in ["latlong2cube", "cube2latlong", "envcdf", "envmap-gen", "brdf-compile", "brdf-render", "imgdiff"]:
        shutil.copy2(BIN_DIR / tool, bin_dir / tool)
    return out, bin_dir, brdfs


def test_a_changed_tool_remakes_only_what_it_made(smoke, tmp_path):
    """The tools' stamps: the same bits at another path change nothing (make -q), one
    tool of other bits re-makes what it made and what follows, nothing else."""
    out, bin_dir, brdfs = copy_of_smoke(smoke, tmp_path)
    args = ["report", *SMOKE_ARGS, f"OUT={out}", f"BRDF_DIR={brdfs}", f"BIN={bin_dir}"]
    assert make("-q", *args, check=False).returncode == 0
    with open(bin_dir / "imgdiff", "ab") as f:
        f.write(b"\0")  # other bits, still the same program
    assert make("-q", *args, check=False).returncode == 1
    lines = planned(make("-n", *args))
    assert sum(f"{bin_dir}/imgdiff" in line for line in lines) == 2 * (4 * 5 + 1), lines  # renders' and checks' errors
    assert not any("brdf-render" in line or "latlong2cube" in line or "brdf-compile" in line for line in lines), lines
    assert any("collect.py" in line for line in lines) and any("report.py" in line for line in lines)
    # A changed shader re-renders (the GL tools load them at run time): one scene's worth
    # of renders and references per scene.
    shaders = tmp_path / "shaders"
    shutil.copytree(SOURCE_DIR / "shaders", shaders)
    (shaders / "render" / "mis.frag").write_text((shaders / "render" / "mis.frag").read_text() + "\n")
    renders = [line for line in planned(make("-n", *args, f"SHADER_DIR={shaders}")) if "brdf-render" in line]
    assert len(renders) == 2 * (4 * 5 + 2), renders


def test_only_env_is_and_mis_depend_on_the_distribution(smoke, tmp_path):
    """What a render does not need is not its prerequisite: a newer distribution file
    re-makes the env-is and mis renders and the references' mis checks, and no
    uniform, brdf-is or convolution render."""
    out, _, brdfs = copy_of_smoke(smoke, tmp_path)
    args = ["report", *SMOKE_ARGS, f"OUT={out}", f"BRDF_DIR={brdfs}"]
    assert not any("brdf-render" in line for line in planned(make("-n", *args)))
    later = (out / "results.csv").stat().st_mtime + 10
    os.utime(out / "envs" / "studio.envcdf", (later, later))
    renders = [line for line in planned(make("-n", *args)) if "brdf-render --quiet" in line]
    modes = sorted(line.split("--mode ")[1].split()[0] for line in renders)
    assert modes == sorted(["env-is"] * 2 * 5 + ["mis"] * 2 * (5 + 1)), renders  # 2 scenes x (ladder + t0.2) + checks
    assert all("--cdf" in line for line in renders), renders


def test_changed_arguments_remake_what_they_change(smoke, tmp_path):
    """Make does not see a recipe's arguments change; the recorded .args files make it:
    RES re-renders every scene but builds no cube, FACE rebuilds the cube too, another
    reference re-renders only the references, and a run with the same arguments
    remakes nothing."""
    out, _, brdfs = copy_of_smoke(smoke, tmp_path)
    args = ["report", f"OUT={out}", f"BRDF_DIR={brdfs}"]
    same = dict(arg.split("=", 1) for arg in SMOKE_ARGS)
    def plan(**changed):
        return planned(make("-n", *args, *(f"{k}={v}" for k, v in {**same, **changed}.items())))
    assert not any("brdf-render" in line for line in plan())
    # Another reference re-renders the references and every comparison, not one render
    # (run for real: make -n does not follow a grouped target's dependents; and first,
    # since a make -n records what it was given and each plan starts from the last).
    renders = sorted(out.glob("scenes/*/*-*.exr"))
    before = {p: p.stat().st_mtime_ns for p in renders}
    errors = [p for p in out.glob("scenes/*/*.json") if not p.name.endswith(".stats.json")]
    make(*args, *(f"{k}={v}" for k, v in same.items()), "REF_DEFINITION=2")
    assert {p: p.stat().st_mtime_ns for p in renders} == before
    for scene in out.glob("scenes/*"):
        assert "--convolution-definition 2" in (scene / "ref.args").read_text()
        assert (scene / "ref.exr").stat().st_mtime_ns > max(before.values())
    assert len(errors) == 2 * (4 * 5 + 1) and all(p.stat().st_mtime_ns > max(before.values()) for p in errors)
    res = plan(RES="24")
    renders = [line for line in res if "brdf-render --quiet" in line]
    assert len(renders) == 2 * (4 * 5 + 2) and all("--resolution 24" in line for line in renders), res
    assert not any("latlong2cube" in line for line in res)
    face = plan(FACE="8")
    assert any("latlong2cube" in line and "--face-size 8" in line for line in face), face
    assert any("envcdf build" in line for line in face)
    assert len([line for line in face if "brdf-render --quiet" in line]) == 2 * (4 * 5 + 2)


def test_the_tools_are_brought_up_to_date_first(smoke, tmp_path):
    """REBUILD=yes (the default) runs cmake --build on BIN's build folder before any
    stamp is taken, under make -n too: a build that changes brdf-render re-renders."""
    out, bin_dir, brdfs = copy_of_smoke(smoke, tmp_path)
    build = tmp_path / "build"
    build.mkdir()
    bin_dir.rename(build / "bin")
    (build / "CMakeCache.txt").write_text("")
    fake = tmp_path / "fake-cmake"
    fake.mkdir()
    log = tmp_path / "cmake-calls"
    # A stand-in cmake: records its arguments and 'rebuilds' brdf-render to other bits.
    (fake / "cmake").write_text(f"#!/bin/bash\necho \"$*\" >> {log}\nprintf x >> {build}/bin/brdf-render\n")
    (fake / "cmake").chmod(0o755)
    env = dict(os.environ, PATH=f"{fake}:{os.environ['PATH']}")
    args = ["report", *SMOKE_ARGS, f"OUT={out}", f"BRDF_DIR={brdfs}", f"BIN={build}/bin", "REBUILD=yes"]
    lines = planned(make("-n", *args, env=env))
    assert log.read_text().split()[:2] == ["--build", str(build)], log.read_text()
    renders = [line for line in lines if f"{build}/bin/brdf-render --quiet" in line]
    assert len(renders) == 2 * (4 * 5 + 2), lines
    # Without a build folder there is nothing to bring up to date: one line, non-zero exit.
    proc = make("-n", "report", *SMOKE_ARGS, f"OUT={out}", f"BIN={tmp_path}/elsewhere/bin", "REBUILD=yes", check=False)
    assert proc.returncode != 0 and "no CMake build of BIN=" in proc.stderr, proc.stderr


def test_a_failed_render_leaves_no_result(tmp_path):
    # The runner gives one render a 1 KiB file-size limit: its EXR cannot be written.
    runner = tmp_path / "runner.sh"
    runner.write_text("#!/bin/bash\ncase \"$*\" in *mis-spp64*) ulimit -f 1;; esac\nexec \"$@\"\n")
    runner.chmod(0o755)
    out = tmp_path / "out"
    proc = make("report", "SCENES=smoke", "BRDFS=lambert", "MODES=mis", "SPP=4 64", "TIMES=0.1", "RES=32",
                "FACE=16", "CHECK_SPP=256", f"OUT={out}", f"RUNNER={runner}", "-k", check=False)
    assert proc.returncode != 0
    scene = out / "scenes" / "lambert@studio@front"
    assert (scene / "mis-spp4.exr").is_file() and (scene / "mis-spp4.json").is_file()
    assert not list(scene.glob("mis-spp64*")), sorted(p.name for p in scene.iterdir())
    assert not (out / "results.csv").exists() and not (out / "report.md").exists()


def test_a_directional_scene_builds_no_cube_and_no_distribution(tmp_path):
    """The stiff set's IBL-free scenes: only directional renders, none of them given
    --ibl or --cdf, and no latlong2cube, envcdf or mis check anywhere in the plan."""
    out = tmp_path / "out"
    proc = make("-n", "report", "SCENES=stiff", "ENVS=sun-dir", "RES=16", "SPP=4 16", "TIMES=0.1", f"OUT={out}")
    lines = planned(proc)
    renders = [line for line in lines if "brdf-render" in line]
    scenes = {"ggx-1e-3@sun-dir@front", "ggx-1e-4@sun-dir@front", "lambert@sun-dir@front"}
    assert len(renders) == len(scenes) * (2 + 1 + 1), proc.stdout  # the ladder, one equal-time render, the reference
    assert all("--mode directional" in line and "--light-dir 0,1,1" in line for line in renders), renders
    assert not any("--ibl" in line or "--cdf" in line or "--mode mis" in line for line in renders), renders
    assert not any("latlong2cube" in line or "envcdf" in line or "envmap-gen" in line for line in lines), proc.stdout
    assert {s for s in scenes if any(f"/scenes/{s}/directional-spp4" in line for line in renders)} == scenes
    # The same plan with a map does build the cube and the distribution: the test could see them.
    with_ibl = make("-n", "report", "SCENES=stiff", "BRDFS=lambert", "ENVS=black", "RES=16", "SPP=4", "TIMES=0.1",
                    f"OUT={out}").stdout
    assert "latlong2cube" in with_ibl and "envcdf build" in with_ibl


def test_the_stiff_set_has_ggx_1e4(tmp_path):
    """GGX alpha 1e-4 (in ggx.brdf's range since --check passes there) reaches the
    renders, under the sky and the sun and under the directional light."""
    proc = make("-n", "report", "SCENES=stiff", "BRDFS=ggx-1e-4", "RES=16", "SPP=4", "TIMES=0.1", f"OUT={tmp_path}")
    renders = [line for line in proc.stdout.splitlines() if "brdf-render" in line and "ggx.brdfc" in line]
    assert renders and all("--param alpha=0.0001" in line for line in renders), proc.stdout
    assert {s for s in ("ggx-1e-4@sky-sun@front", "ggx-1e-4@sun-dir@front")
            if any(f"/scenes/{s}/" in line for line in renders)} == {"ggx-1e-4@sky-sun@front", "ggx-1e-4@sun-dir@front"}


def test_the_stiff_set_has_ward_1e3_by_0p5(tmp_path):
    """ward_xy's alphas reach the render: 1e-3 along X and 0.5 along Y."""
    proc = make("-n", "report", "SCENES=stiff", "BRDFS=ward-1e-3x0.5", "RES=16", "SPP=4", "TIMES=0.1", f"OUT={tmp_path}")
    renders = [line for line in proc.stdout.splitlines() if "brdf-render" in line and "ward_xy.brdfc" in line]
    assert renders and all("--param alpha_x=0.001 --param alpha_y=0.5" in line for line in renders), proc.stdout


def test_mis_variants_render_with_their_options_and_get_their_table(tmp_path):
    """MODES words mis+ALLOCATION+HEURISTIC: each renders mis with those options (read back from
    the EXR's metadata, not the plan), and the report holds each against the best single technique."""
    out = tmp_path / "out"
    variants = ["mis+per-pixel+optimal", "mis+0p25+power", "mis+auto"]
    make("report", "SCENES=smoke", "BRDFS=lambert", "ENVS=studio", f"MODES=env-is brdf-is mis {' '.join(variants)}",
         "SPP=4 16", "TIMES=0.1", "RES=16", "FACE=16", "CHECK_SPP=64", f"OUT={out}")
    scene = out / "scenes" / "lambert@studio@front"
    expected = {"mis+per-pixel+optimal": ("per-pixel", "optimal"), "mis+0p25+power": ("fixed", "power"),
                "mis+auto": ("auto", "balance")}
    for variant, (allocation, heuristic) in expected.items():
        _, attrs = read_exr(scene / f"{variant}-spp16.exr")
        assert attrs["brdfibl:mode"] == "mis", attrs
        assert (attrs["brdfibl:misAllocation"], attrs["brdfibl:misHeuristic"]) == (allocation, heuristic), variant
    _, attrs = read_exr(scene / "mis+0p25+power-t0p1.exr")
    assert float(attrs["brdfibl:misEnvFraction"]) == 0.25
    md = (out / "report.md").read_text()
    table = md[md.index("## MIS over the best single technique"):].split("\n\n")[1].splitlines()
    header = [c.strip() for c in table[0].strip("|").split("|")]
    assert header[:2] == ["scene", "mis"] and sorted(header[2:]) == sorted(variants), table


def slopes_table(md):
    """The report's 'Convergence slopes' table: {scene: {method: slope text}}."""
    lines = md[md.index("## Convergence slopes"):].split("\n\n")[1].splitlines()
    methods = [c.strip() for c in lines[0].strip("|").split("|")][1:]
    table = {}
    for line in lines[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        table[re.sub(r"\[([^]]*)\].*", r"\1", cells[0])] = dict(zip(methods, cells[1:]))
    return table


def test_the_samplers_dimension_and_each_methods_convergence_slope(tmp_path):
    """SAMPLERS="random sobol": each mode's renders under both samplers side by side (random's
    names as before, MODE+sobol-BUDGET for sobol's), the CSV's sampler column from the renders'
    metadata, and the report's slope of log relMSE over log seconds per method, recomputed
    here from the renders' own imgdiff and stats files."""
    out = tmp_path / "out"
    make("report", "SCENES=smoke", "BRDFS=lambert", "MODES=env-is brdf-is", "SAMPLERS=random sobol", "SPP=4 16 64 256",
         "TIMES=0.1", "RES=16", "FACE=16", "CHECK_SPP=256", f"OUT={out}", "-j2")
    scene = out / "scenes" / "lambert@studio@front"
    methods = ["env-is", "env-is+sobol", "brdf-is", "brdf-is+sobol"]
    budgets = ["spp4", "spp16", "spp64", "spp256", "t0p1"]
    with open(out / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert sorted((r["mode"], r["sampler"], r["budget"]) for r in rows) == sorted(
        (m.split("+")[0], "sobol" if "+" in m else "random", b) for m in methods for b in budgets)
    for r in rows:
        name = Path(r["file"]).name
        assert name == f"{r['mode']}{'+sobol' if r['sampler'] == 'sobol' else ''}-{r['budget']}.exr", name
        assert read_exr(r["file"])[1]["brdfibl:sampler"] == r["sampler"]
        # sobol has no variance image (brdf-render refuses one), random keeps its own.
        assert Path(r["file"].replace(".exr", ".variance.exr")).exists() == (r["sampler"] == "random")
    # The slope from the files: relMSE from each render's imgdiff JSON, seconds its object samples
    # times its method's least render seconds per object sample.
    renders = {m: [(json.loads((scene / f"{m}-{b}.json").read_text())["overall"]["relmse"],
                    json.loads((scene / f"{m}-{b}.stats.json").read_text())[0]) for b in budgets] for m in methods}
    table = slopes_table((out / "report.md").read_text())["lambert@studio@front"]
    assert sorted(table) == sorted(methods), table
    slopes = {}
    for m, pts in renders.items():
        cost = min(s["render_seconds"] / s["object_samples"] for _, s in pts)
        lx = np.log([s["object_samples"] * cost for _, s in pts])
        slopes[m] = np.polyfit(lx, np.log([e for e, _ in pts]), 1)[0]
        assert float(table[m]) == pytest.approx(slopes[m], abs=0.0051), (m, table[m], slopes[m])
    # The per-scene table has the same slopes in its own column.
    md = (out / "report.md").read_text()
    header = next(line for line in md.splitlines() if line.startswith("| method |"))
    col = [c.strip() for c in header.strip("|").split("|")].index("slope log relMSE / log s")
    for m in methods:
        line = next(line for line in md.splitlines() if line.startswith(f"| {m} |"))
        assert [c.strip() for c in line.strip("|").split("|")][col] == table[m]
    assert "Cost per sample of sobol over random: env-is " in md
    # Lambert under the studio map is smooth enough for sobol to pay off: the sampler reached the
    # renders. Over the ladder's rungs only (4 to 256 spp, fixed counts, so the same for a seed on
    # every run: env-is -1.00, sobol -1.89; brdf-is -0.84, sobol -1.43). The equal-time render's
    # count comes from the clock, and a sobol render of an odd count can sit off the line: with
    # it, env-is under sobol measured -1.42 on one run and -1.17 on another against -1.04.
    ladder = {m: np.polyfit(np.log([s["object_samples"] for _, s in pts[:4]]), np.log([e for e, _ in pts[:4]]), 1)[0]
              for m, pts in renders.items()}
    assert all(ladder[f"{m}+sobol"] < ladder[m] - 0.2 for m in ["env-is", "brdf-is"]), ladder
    proc = make("-n", "report", "SCENES=smoke", "SAMPLERS=random halton", f"OUT={out}", check=False)
    assert proc.returncode != 0 and "unknown sampler 'halton'" in proc.stderr, proc.stderr

"""Makefile.pipeline's RUNNER on real schedulers: the smoke target through a
private single-node Slurm (srun) and through GNU parallel's semaphore (sem).
Every heavy step must run as a job of the scheduler, the fixed-sample renders
must equal a local run's bit for bit, the CSV must have the same rows, and a
render cancelled by scancel mid-way must leave no file that Make takes as done."""
import csv
import os
import re
import shutil
import subprocess
import time
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from conftest import BIN_DIR, SOURCE_DIR, read_exr, scaled
from private_slurm import missing_programs, private_slurm

MAKE = ["make", "--no-print-directory", "-f", str(SOURCE_DIR / "Makefile.pipeline"), "-C", str(SOURCE_DIR),
        f"BIN={BIN_DIR}", "REBUILD=no"]
SRUN = "srun -n1 -c1 --quiet"
SMOKE_SCENES = ["lambert@studio@front", "ggx-0.3@studio@front"]
# The columns that depend on the pixels only (not on the clock, nor on where the files are).
FIXED_COLUMNS = ["scene", "mode", "budget", "spp", "passes", "object_samples", "mse", "relmse", "nan_count",
                 "rel_variance", "median_ratio", "light_median_ratio", "energy_ratio"]
NOT_INSTALLED = "{} not installed (scripts/install-deps.sh installs slurm-wlm, munge and parallel)"


def make(*args, env=None, check=True):
    proc = subprocess.run(MAKE + list(map(str, args)), capture_output=True, text=True, env=env,
                          timeout=scaled(900))
    if check and proc.returncode != 0:
        raise AssertionError(f"make {' '.join(map(str, args))} exited {proc.returncode}:\n"
                             f"{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}")
    return proc


def heavy_steps(stdout, runner):
    """The tools make ran through RUNNER, counted by name (from the recipe lines it echoed)."""
    return Counter(Path(line[len(runner):].split()[0]).name for line in stdout.splitlines()
                   if line.startswith(runner + " "))


def rows(out):
    with open(out / "results.csv", newline="") as f:
        return list(csv.DictReader(f))


def assert_same_results(out, local):
    """The sample-ladder renders and the references equal the local run's bit for bit,
    and the CSV has the same rows with the same pixel-derived values."""
    fixed = [p.relative_to(local) for p in sorted(local.glob("scenes/*/*.exr")) if "-t" not in p.name]
    assert len(fixed) == len(SMOKE_SCENES) * (4 * 4 * 2 + 3), fixed  # spp renders + variances, ref, check + variance
    for name in fixed:
        mine, theirs = read_exr(out / name)[0], read_exr(local / name)[0]
        assert np.array_equal(mine, theirs), f"{name}: differs from the local run's"
    key = lambda r: (r["scene"], r["mode"], r["budget"])  # noqa: E731
    here, there = {key(r): r for r in rows(out)}, {key(r): r for r in rows(local)}
    assert sorted(here) == sorted(there) and len(here) == len(rows(local)) == len(SMOKE_SCENES) * 4 * 5
    for k, r in here.items():
        if r["budget"].startswith("spp"):
            assert [r[c] for c in FIXED_COLUMNS] == [there[k][c] for c in FIXED_COLUMNS], k


@pytest.fixture(scope="module")
def local_smoke(tmp_path_factory):
    out = tmp_path_factory.mktemp("local")
    make("smoke", f"OUT={out}", "-j2")
    return out / "smoke"


@pytest.fixture(scope="module")
def slurm(tmp_path_factory):
    missing = missing_programs()
    if missing:
        pytest.skip(NOT_INSTALLED.format(", ".join(missing)))
    with private_slurm(tmp_path_factory.mktemp("slurm")) as cluster:
        yield cluster


@pytest.fixture(scope="module")
def slurm_smoke(slurm, local_smoke, tmp_path_factory):
    out = tmp_path_factory.mktemp("slurm-out")
    proc = make("smoke", f"OUT={out}", f"RUNNER={SRUN}", "-j2", env=slurm.env)
    return {"out": out / "smoke", "make": proc}


def test_smoke_through_slurm_runs_every_heavy_step_as_a_job(slurm, slurm_smoke):
    steps = heavy_steps(slurm_smoke["make"].stdout, SRUN)
    # 2 scenes x (4 modes x 5 budgets + reference + its check); one cube, one distribution, two BRDFs.
    assert steps == {"brdf-render": 44, "latlong2cube": 1, "envcdf": 1, "brdf-compile": 2}, steps
    jobs = slurm.jobs()
    assert Counter(j["Name"] for j in jobs) == steps, jobs
    assert all(j["JobState"] == "COMPLETED" and j["ExitCode"] == "0:0" and j["NodeList"] == "node0"
               for j in jobs), [j for j in jobs if j["JobState"] != "COMPLETED"]


def test_smoke_through_slurm_gives_the_local_results(slurm_smoke, local_smoke):
    assert_same_results(slurm_smoke["out"], local_smoke)


def test_a_render_cancelled_by_scancel_leaves_nothing_make_takes_as_done(slurm, slurm_smoke):
    """An equal-time render of 60 s (many passes) in the smoke run's folder, cancelled
    once Slurm runs it: make fails, no output of it exists, make -q still wants it."""
    out = slurm_smoke["out"]
    target = out / "scenes" / "lambert@studio@front" / "mis-t60"
    args = ["SCENES=smoke", "RES=32", "FACE=16", "SPP=4 16 64 256", "TIMES=60", "CHECK_SPP=1024", f"OUT={out}",
            f"RUNNER={SRUN}", f"{target}.exr"]
    before = {j["JobId"] for j in slurm.jobs()}
    proc = subprocess.Popen(MAKE + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=slurm.env)
    try:
        job = None
        end = time.time() + scaled(120)
        while job is None:
            assert proc.poll() is None, f"make exited {proc.returncode} before its job ran: {proc.communicate()}"
            assert time.time() < end, "the render's job never ran"
            queue = subprocess.run(["squeue", "-h", "-t", "RUNNING", "-o", "%i %j"], capture_output=True,
                                   text=True, env=slurm.env, check=True).stdout.split()
            job = queue[0] if queue[1:2] == ["brdf-render"] else None
            time.sleep(0.2)
        time.sleep(3)  # into its passes: past the GL set-up and mis's probe
        subprocess.run(["scancel", job], env=slurm.env, check=True)
        stdout, stderr = proc.communicate(timeout=scaled(120))
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode != 0, stdout + stderr
    for suffix in [".exr", ".png", ".variance.exr", ".stats.json", ".json"]:
        assert not Path(f"{target}{suffix}").exists(), f"{target}{suffix} left by a cancelled job"
    # What the renderer may leave is its checkpoint, marked incomplete, under a name no rule makes.
    checkpoint = Path(f"{target}.checkpoint.exr")
    if checkpoint.exists():
        assert read_exr(checkpoint)[1]["brdfibl:complete"] == "false"
    assert subprocess.run(MAKE + ["-q"] + args, env=slurm.env).returncode == 1
    end = time.time() + 30  # slurmctld logs the job once it has ended, which may follow srun's exit
    while not [j for j in slurm.jobs() if j["JobId"] not in before] and time.time() < end:
        time.sleep(0.2)
    cancelled = [j for j in slurm.jobs() if j["JobId"] not in before]
    assert [(j["JobId"], j["JobState"]) for j in cancelled] == [(job, "CANCELLED")], cancelled


@pytest.fixture(scope="module")
def sem_home(tmp_path_factory):
    if shutil.which("sem") is None:
        pytest.skip(NOT_INSTALLED.format("sem (GNU parallel)"))
    home = tmp_path_factory.mktemp("parallel-home")
    return home


def test_smoke_through_gnu_parallel_sem(sem_home, local_smoke, tmp_path):
    # Each sem appends its job to one log (--joblog +FILE): command, exit value and signal.
    joblog = tmp_path / "joblog"
    runner = f"sem --will-cite --id brdfibl-test -j2 --fg --joblog +{joblog}"
    env = dict(os.environ, PARALLEL_HOME=str(sem_home))
    proc = make("smoke", f"OUT={tmp_path / 'out'}", f"RUNNER={runner}", "-j2", env=env)
    steps = heavy_steps(proc.stdout, runner)
    assert steps == {"brdf-render": 44, "latlong2cube": 1, "envcdf": 1, "brdf-compile": 2}, steps
    # Seq Host Starttime JobRuntime Send Receive Exitval Signal Command
    logged = [line.split("\t") for line in joblog.read_text().splitlines() if line.strip()]
    assert Counter(Path(f[8].split()[0]).name for f in logged) == steps, logged
    assert all(f[6] == "0" and f[7] == "0" for f in logged), logged
    outputs = [re.search(r" (?:--export|-o) (\S+)", f[8]).group(1) for f in logged]
    assert all(Path(o).exists() or Path(o + ".exr").exists() for o in outputs), outputs
    assert_same_results(tmp_path / "out" / "smoke", local_smoke)

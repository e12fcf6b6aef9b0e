"""Faults (issue 9): an output folder that cannot be written, a full disk, a
process killed while writing, inputs that change under their caches, GPU
memory exhausted; and the limits that refuse sizes before allocating, with
--allow-huge. Each: one clear line, a non-zero exit, no partial output."""
import os
import resource
import shutil
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from conftest import SOURCE_DIR, one_line, read_exr, run, scaled, tool

LAMBERT = SOURCE_DIR / "brdfs" / "lambert.brdf"
SKY = SOURCE_DIR / "envmaps" / "sky-sun.exr"


@pytest.fixture(scope="module")
def cube(tmp_path_factory):
    path = tmp_path_factory.mktemp("cube") / "sky16.exr"
    run("latlong2cube", SKY, "-o", path, "--face-size", "16")
    return path


def writers(out, cube):
    """One command per kind of writer: EXR+PNG, EXR cube, binary cache, compiled BRDF, JSON."""
    return {
        "brdf-render": [tool("brdf-render"), LAMBERT, "--quiet", "--ibl", cube, "--resolution", "64", "--samples", "8",
                        "--export", out / "r"],
        "latlong2cube": [tool("latlong2cube"), SKY, "-o", out / "c.exr", "--face-size", "64"],
        "envcdf": [tool("envcdf"), "build", cube, "-o", out / "c.envcdf"],
        "brdf-compile": [tool("brdf-compile"), LAMBERT, "-o", out / "l.brdfc"],
        "stats": [tool("brdf-render"), LAMBERT, "--quiet", "--ibl", cube, "--resolution", "4", "--samples", "8",
                  "--export", out / "s.png", "--stats", out / "s.json"],
    }


# ---- a folder that cannot be written ----

def test_output_folder_under_a_regular_file(tmp_path, cube):
    (tmp_path / "file").write_text("x")
    for name, cmd in writers(tmp_path / "file", cube).items():
        proc = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=scaled(120))
        assert proc.returncode == 1, (name, proc.stderr)
        one_line(proc, "output folder does not exist")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]


def in_mount_namespace(script):
    """Runs a shell script in a private mount namespace (root ignores file modes, not a read-only mount)."""
    if not shutil.which("unshare"):
        pytest.skip("unshare (util-linux) is missing")
    probe = subprocess.run(["unshare", "-m", "true"], capture_output=True, text=True)
    if probe.returncode != 0:
        pytest.skip(f"no mount namespaces here: {probe.stderr.strip()}")
    return subprocess.run(["unshare", "-m", "sh", "-ec", script], capture_output=True, text=True, timeout=scaled(300))


def test_read_only_output_folder(tmp_path, cube):
    out = tmp_path / "out"
    out.mkdir()
    (out / "earlier.exr").write_bytes(b"earlier")
    cmds = writers(out, cube)
    script = f"mount --bind {out} {out}; mount -o remount,ro,bind {out}\n"
    for name, cmd in cmds.items():
        script += " ".join(f"'{c}'" for c in cmd) + f" 2>{tmp_path}/{name}.err && exit 9 || echo $? >{tmp_path}/{name}.rc\n"
    proc = in_mount_namespace(script)
    assert proc.returncode == 0, proc.stderr
    for name in cmds:
        assert (tmp_path / f"{name}.rc").read_text().strip() == "1", name
        err = (tmp_path / f"{name}.err").read_text().strip().splitlines()
        assert len(err) == 1 and "output folder is not writable" in err[0], (name, err)
    assert sorted(p.name for p in out.iterdir()) == ["earlier.exr"]
    assert (out / "earlier.exr").read_bytes() == b"earlier"


# ---- a full disk ----

def file_size_limit(limit):
    def apply():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # so write() fails with EFBIG instead of killing the process
    return apply


@pytest.mark.parametrize("name", ["brdf-render", "latlong2cube", "envcdf", "brdf-compile", "stats"])
def test_file_size_limit_fails_the_write_and_leaves_nothing(tmp_path, cube, name):
    out = tmp_path / "out"
    out.mkdir()
    cmd = [str(c) for c in writers(out, cube)[name]]
    # Large enough for the small files before the one that fails, too small for it.
    # stats: a 4x4 PNG (~150 bytes) fits, its JSON (~270 bytes) does not.
    limit = {"brdf-render": 20000, "latlong2cube": 20000, "envcdf": 4000, "brdf-compile": 1000, "stats": 200}[name]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=scaled(120), preexec_fn=file_size_limit(limit))
    assert proc.returncode == 1, proc.stderr
    one_line(proc, "cannot write", "File too large")
    # --stats is written after the images, which are complete by then: only it must be missing.
    left = [p.name for p in out.iterdir()]
    assert left == (["s.png"] if name == "stats" else []), f"partial output or a temporary left behind: {left}"
    # The same command without the limit works: the limit, nothing else, made it fail.
    subprocess.run(cmd, check=True, capture_output=True, timeout=scaled(120))


def test_full_tmpfs_fails_with_no_space_and_keeps_the_earlier_files(tmp_path, cube):
    out = tmp_path / "out"
    out.mkdir()
    render = " ".join(f"'{c}'" for c in [tool("brdf-render"), LAMBERT, "--quiet", "--ibl", cube, "--samples", "8"])
    # 64 KiB: the 8x8 render fits, the 128x128 one (a 256 KiB EXR) does not.
    script = (f"mount -t tmpfs -o size=64k tmpfs {out}\n"
              f"{render} --resolution 8 --export {out}/r\n"
              f"cp {out}/r.exr {tmp_path}/before.exr\n"
              f"{render} --resolution 128 --export {out}/r 2>{tmp_path}/err && exit 9 || echo $? >{tmp_path}/rc\n"
              f"ls -A {out} >{tmp_path}/ls\n"
              f"cmp {out}/r.exr {tmp_path}/before.exr\n")
    proc = in_mount_namespace(script)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "rc").read_text().strip() == "1"
    err = (tmp_path / "err").read_text().strip().splitlines()
    assert len(err) == 1 and "cannot write EXR" in err[0] and "No space left on device" in err[0], err
    assert (tmp_path / "ls").read_text().split() == ["r.exr", "r.png"]


# ---- killed while writing ----

def test_kill_9_while_writing_leaves_the_earlier_file_intact(tmp_path):
    out = tmp_path / "c.exr"
    run("latlong2cube", SKY, "-o", out, "--face-size", "8")
    earlier = out.read_bytes()
    # zip at face 384: a few tenths of a second of writing, the window we kill in.
    proc = subprocess.Popen([tool("latlong2cube"), SKY, "-o", out, "--face-size", "384", "--compression", "zip"],
                            stderr=subprocess.DEVNULL)
    end = time.time() + scaled(60)
    temps = []
    while not temps:
        temps = [p for p in tmp_path.iterdir() if p.name.startswith(".c.tmp-")]
        assert proc.poll() is None, "finished before its output was caught in the middle of writing"
        assert time.time() < end
        time.sleep(0.002)
    proc.kill()
    proc.wait()
    assert proc.returncode == -signal.SIGKILL
    assert out.read_bytes() == earlier  # no partial file took its place
    pixels, attrs = read_exr(out)
    assert pixels.shape == (8, 48, 3) and attrs["brdfibl:cubeLayout"] == "strip"
    # What kill -9 can leave is the hidden temporary, never the target's name: Make cannot mistake it.
    assert all(p.name.startswith(".c.tmp-") for p in tmp_path.iterdir() if p.name != "c.exr")


# ---- inputs that change under their caches ----

def test_brdfc_whose_brdf_changed_is_refused_by_the_renderer(tmp_path, cube):
    src = tmp_path / "l.brdf"
    src.write_text(LAMBERT.read_text())
    run("brdf-compile", src, "-o", tmp_path / "l.brdfc")
    args = [tmp_path / "l.brdfc", "--quiet", "--ibl", cube, "--resolution", "4", "--samples", "8"]
    run("brdf-render", *args, "--export", tmp_path / "ok")
    src.write_text(LAMBERT.read_text() + "\n// edited\n")
    proc = run("brdf-render", *args, "--export", tmp_path / "stale", check=False)
    assert proc.returncode == 1
    one_line(proc, "l.brdfc", "stale", "changed since it was compiled", "brdf-compile")
    assert not list(tmp_path.glob("stale*"))


def test_envcdf_of_a_map_that_changed_is_refused(tmp_path, cube):
    env = tmp_path / "map.exr"
    shutil.copy(cube, env)
    run("envcdf", "build", env, "-o", tmp_path / "map.envcdf")
    args = [LAMBERT, "--quiet", "--ibl", env, "--cdf", tmp_path / "map.envcdf", "--resolution", "4", "--samples", "8"]
    run("brdf-render", *args, "--export", tmp_path / "ok")
    pixels, attrs = read_exr(env)
    pixels[0, 0, :] *= 2  # one texel brighter: same size, same layout, other hash
    from conftest import write_exr
    write_exr(env, pixels, {k: v for k, v in attrs.items() if k.startswith("brdfibl:")})
    proc = run("brdf-render", *args, "--export", tmp_path / "stale", check=False)
    assert proc.returncode == 1
    one_line(proc, "map.envcdf", "another environment map", "envcdf build")
    assert not list(tmp_path.glob("stale*"))


# ---- GPU memory ----

def address_space_limit(limit):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    return apply


def address_sanitized(binary):
    # AddressSanitizer maps terabytes of shadow address space at start-up, which an
    # address-space limit forbids: such a build aborts before it runs (scripts/test-sanitizers.sh).
    return b"__asan_init" in Path(binary).read_bytes()


def test_gpu_out_of_memory_is_a_clear_error(tmp_path):
    if address_sanitized(tool("brdf-render")):
        pytest.skip("an address-space limit cannot hold an AddressSanitizer build")
    # llvmpipe keeps textures in process memory: 1.5 GB of address space leaves no room for a 2 GB target.
    proc = subprocess.run([tool("brdf-render"), str(LAMBERT), "--quiet", "--mode", "directional", "--allow-huge",
                           "--resolution", "16384x8192", "--export", str(tmp_path / "r")], capture_output=True,
                          text=True, timeout=scaled(120), preexec_fn=address_space_limit(1536 << 20))
    assert proc.returncode == 1
    one_line(proc, "GL_OUT_OF_MEMORY", "16384x8192", "smaller image")
    assert list(tmp_path.iterdir()) == []


def test_resolution_beyond_the_drivers_texture_size(tmp_path):
    proc = run("brdf-render", LAMBERT, "--quiet", "--mode", "directional", "--allow-huge", "--resolution", "1x100000",
               "--export", tmp_path / "r", check=False)
    assert proc.returncode == 1
    one_line(proc, "GL_MAX_TEXTURE_SIZE", "1x100000")
    assert list(tmp_path.iterdir()) == []


# ---- limits ----

@pytest.mark.parametrize("name,args,what", [
    ("brdf-render", [LAMBERT, "--resolution", "16385x8"], "image side limit 16384"),
    ("brdf-render", [LAMBERT, "--resolution", "8193x8192"], "render pixels (width x height) limit"),
    ("brdf-render", [LAMBERT, "--samples", "1048578"], "samples per pixel and pass limit 1048576"),
    ("brdf-render", [LAMBERT, "--samples", "1", "--mode", "uniform", "--passes", "16777217"],
     "passes limit 16777216"),
    ("brdf-render", [LAMBERT, "--samples", "1024", "--passes", "16385"], "samples per pixel (samples x passes) limit"),
    ("latlong2cube", [SKY, "-o", "OUT/c.exr", "--face-size", "8193"], "cube face size limit 8192"),
    ("envcdf", ["build", SKY, "-o", "OUT/c.envcdf", "--face-size", "8193"], "cube face size limit 8192"),
    ("envmap-gen", ["sky-sun", "--width", "16386", "-o", "OUT/m.exr"], "lat-long width limit 16384"),
])
def test_limits_refuse_before_any_work(tmp_path, name, args, what):
    args = [str(a).replace("OUT", str(tmp_path)) for a in args]
    extra = ["--quiet", "--export", str(tmp_path / "r")] if name == "brdf-render" else []
    start = time.time()
    proc = run(name, *args, *extra, check=False)
    assert proc.returncode == 64
    one_line(proc, what, "--allow-huge")
    assert list(tmp_path.iterdir()) == []
    assert time.time() - start < scaled(30)  # refused, not attempted


def test_limits_refuse_cube2latlong_and_envcdf_sample(tmp_path, cube):
    proc = run("cube2latlong", cube, "-o", tmp_path / "l.exr", "--width", "16386", check=False)
    assert proc.returncode == 64
    one_line(proc, "lat-long width limit", "--allow-huge")
    run("envcdf", "build", cube, "-o", tmp_path / "c.envcdf")
    proc = run("envcdf", "sample", tmp_path / "c.envcdf", "--count", str((1 << 26) + 1), "-o", tmp_path / "s.csv",
               check=False)
    assert proc.returncode == 64
    one_line(proc, "sample count limit", "--allow-huge")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.envcdf"]


def test_allow_huge_lifts_a_limit(tmp_path, cube):
    args = [LAMBERT, "--quiet", "--ibl", cube, "--mode", "brdf-is", "--resolution", "1", "--samples", "1048578",
            "--export", tmp_path / "r.exr"]
    assert run("brdf-render", *args, check=False).returncode == 64
    run("brdf-render", *args, "--allow-huge")
    pixels, attrs = read_exr(tmp_path / "r.exr")
    assert attrs["brdfibl:spp"] == "1048578" and attrs["brdfibl:complete"] == "true"
    assert pixels[0, 0, 3] == 1 and np.all(pixels[0, 0, :3] > 0)

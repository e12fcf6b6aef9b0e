"""Hostile input (issue 22): outputs that are inputs, full disks, inputs that are
not files, crafted headers, NaN maps and options, limits, damaged caches, two
outputs of one name. Each is refused with one line and a non-zero exit, in
shared code (core/input_file, core/output_guard, core/checked_file,
cli/number_checks, core/checksum), so every tool behaves alike."""
import os
import re
import resource
import shutil
import signal
import stat
import struct
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from conftest import SOURCE_DIR, one_line, read_exr, run, scaled, tool, write_exr

BRDFS = SOURCE_DIR / "brdfs"
LAMBERT = BRDFS / "lambert.brdf"
SKY = SOURCE_DIR / "envmaps" / "sky-sun.exr"
QUICK = ["--quiet", "--resolution", "8", "--samples", "2"]


def call(args, timeout=60, **kw):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, timeout=scaled(timeout), **kw)


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    """sky.exr (envmap-gen sky-sun --width 64), its cube, its sky.envcdf, and lambert.brdf."""
    d = tmp_path_factory.mktemp("work")
    run("envmap-gen", "sky-sun", "--width", "64", "-o", d / "sky.exr")
    run("latlong2cube", d / "sky.exr", "-o", d / "cube.exr", "--face-size", "8")
    run("envcdf", "build", d / "cube.exr", "-o", d / "sky.envcdf")
    shutil.copy(LAMBERT, d / "lambert.brdf")
    return d


def snapshot(folder):
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}


# ---- 1. an output that is an input ----

OVER_INPUT = {
    "latlong2cube": lambda d: [tool("latlong2cube"), d / "x.exr", "-o", d / "x.exr"],
    "latlong2cube-dotdot": lambda d: [tool("latlong2cube"), d / "x.exr", "-o", d / "sub" / ".." / "x.exr"],
    "latlong2cube-hardlink": lambda d: [tool("latlong2cube"), d / "x.exr", "-o", d / "hard.exr"],
    "latlong2cube-symlink": lambda d: [tool("latlong2cube"), d / "x.exr", "-o", d / "link.exr"],
    "cube2latlong": lambda d: [tool("cube2latlong"), d / "c.exr", "-o", d / "c.exr"],
    "cube2latlong-face": lambda d: [tool("cube2latlong"), d / "f%.exr", "-o", d / "fpx.exr"],
    "envcdf-build": lambda d: [tool("envcdf"), "build", d / "x.exr", "-o", d / "x.exr"],
    "envcdf-sample": lambda d: [tool("envcdf"), "sample", d / "c.envcdf", "--count", "4", "-o", d / "c.envcdf"],
    "envcdf-pdf-image": lambda d: [tool("envcdf"), "pdf-image", d / "c.envcdf", "-o", d / "c.envcdf"],
    "brdf-compile": lambda d: [tool("brdf-compile"), d / "x.brdf", "-o", d / "x.brdf"],
    "render-export": lambda d: [tool("brdf-render"), d / "x.brdf", *QUICK, "--ibl", d / "x.exr", "--export",
                                d / "x.exr"],
    "render-export-stem": lambda d: [tool("brdf-render"), d / "x.brdf", *QUICK, "--ibl", d / "x.exr", "--export",
                                     d / "x"],
    "render-error-log": lambda d: [tool("brdf-render"), d / "x.brdf", *QUICK, "--ibl", d / "c.exr", "--reference",
                                   d / "ref.exr", "--error-log", d / "ref.exr", "--export", d / "out"],
    "render-stats": lambda d: [tool("brdf-render"), d / "x.brdf", *QUICK, "--ibl", d / "c.exr", "--stats",
                               d / "x.brdf", "--export", d / "out"],
    "imgdiff": lambda d: [tool("imgdiff"), d / "x.exr", d / "ref.exr", "--diff-image", d / "x.exr"],
}


@pytest.mark.parametrize("case", sorted(OVER_INPUT))
def test_an_output_that_is_an_input_is_refused(tmp_path, work, case):
    d = tmp_path
    (d / "sub").mkdir()
    shutil.copy(work / "sky.exr", d / "x.exr")
    shutil.copy(work / "cube.exr", d / "c.exr")
    shutil.copy(work / "sky.envcdf", d / "c.envcdf")
    shutil.copy(LAMBERT, d / "x.brdf")
    run("brdf-render", d / "x.brdf", *QUICK, "--ibl", d / "c.exr", "--export", d / "ref.exr")
    run("latlong2cube", d / "x.exr", "-o", d / "f%.exr", "--layout", "faces", "--face-size", "8")
    os.link(d / "x.exr", d / "hard.exr")
    os.symlink(d / "x.exr", d / "link.exr")
    before = snapshot(d)
    proc = call(OVER_INPUT[case](d))
    assert proc.returncode == 64, (proc.returncode, proc.stderr)
    one_line(proc, "is also an input of this command")
    assert snapshot(d) == before  # the input is intact and nothing was added
    assert not [p for p in d.iterdir() if ".tmp-" in p.name]


# ---- 2. every write checked before any rename ----

def in_mount_namespace(script):
    if not shutil.which("unshare") or subprocess.run(["unshare", "-m", "true"], capture_output=True).returncode:
        pytest.skip("no mount namespaces here")
    return subprocess.run(["unshare", "-m", "sh", "-ec", script], capture_output=True, text=True,
                          timeout=scaled(300))


def quoted(args):
    return " ".join(f"'{a}'" for a in args)


def test_a_full_28k_disk_keeps_the_earlier_exr_and_png(tmp_path, work):
    out = tmp_path / "fs"
    out.mkdir()
    render = quoted([tool("brdf-render"), work / "lambert.brdf", "--quiet", "--ibl", work / "sky.exr",
                     "--samples", "4"])
    script = (f"mount -t tmpfs -o size=28k tmpfs {out}\n"
              f"{render} --resolution 24 --export {out}/r\n"
              f"cp {out}/r.exr {out}/r.png {tmp_path}/\n"
              f"{render} --resolution 32 --export {out}/r 2>{tmp_path}/err && exit 9 || echo $? >{tmp_path}/rc\n"
              f"ls -A {out} >{tmp_path}/ls\n"
              f"cmp {out}/r.exr {tmp_path}/r.exr\ncmp {out}/r.png {tmp_path}/r.png\n")
    proc = in_mount_namespace(script)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (tmp_path / "rc").read_text().strip() == "1"
    err = (tmp_path / "err").read_text().strip().splitlines()
    assert len(err) == 1 and "cannot write" in err[0] and "No space left on device" in err[0], err
    assert (tmp_path / "ls").read_text().split() == ["r.exr", "r.png"]


@pytest.mark.parametrize("what", ["png", "faces"])
def test_a_full_disk_fails_a_png_and_a_set_of_faces_whole(tmp_path, work, what):
    out = tmp_path / "fs"
    out.mkdir()
    cmd = {"png": [tool("brdf-render"), work / "lambert.brdf", "--quiet", "--ibl", work / "sky.exr", "--samples",
                   "1", "--resolution", "256", "--export", f"{out}/r.png"],
           "faces": [tool("latlong2cube"), work / "sky.exr", "-o", f"{out}/c%.exr", "--layout", "faces",
                     "--face-size", "40", "--compression", "none"]}[what]
    # A 256x256 PNG of a noisy sphere does not fit 8 KiB, nor six 40x40 float faces (115 KB) 64 KiB.
    size = "8k" if what == "png" else "64k"
    script = (f"mount -t tmpfs -o size={size} tmpfs {out}\n"
              f"{quoted(cmd)} 2>{tmp_path}/err && exit 9 || echo $? >{tmp_path}/rc\nls -A {out} >{tmp_path}/ls\n")
    proc = in_mount_namespace(script)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (tmp_path / "rc").read_text().strip() == "1"
    err = (tmp_path / "err").read_text().strip().splitlines()
    assert len(err) == 1 and "cannot write" in err[0] and "No space left on device" in err[0], err
    assert (tmp_path / "ls").read_text().split() == []


def test_a_file_size_signal_leaves_no_temporary(tmp_path, work):
    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (20000, 20000))  # SIGXFSZ left at its default: kill
    proc = call([tool("latlong2cube"), work / "sky.exr", "-o", tmp_path / "c.exr", "--face-size", "64"],
                preexec_fn=limit)
    assert proc.returncode == 1, (proc.returncode, proc.stderr)
    one_line(proc, "cannot write", "File too large")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("cmd", [["imgdiff", "SKY", "SKY", "--json"], ["envcdf", "info", "CDF"],
                                 ["brdf-compile", LAMBERT, "--list-params"]])
def test_a_failed_write_to_stdout_fails(work, cmd):
    args = [str(a).replace("SKY", str(work / "sky.exr")).replace("CDF", str(work / "sky.envcdf")) for a in cmd]
    with open("/dev/full", "w") as full:
        proc = subprocess.run([tool(args[0]), *args[1:]], stdout=full, stderr=subprocess.PIPE, text=True,
                              timeout=scaled(60))
    assert proc.returncode == (4 if args[0] == "imgdiff" else 1), proc.stderr
    one_line(proc, "standard output", "No space left on device")


# ---- 3. inputs that are not regular files ----

def not_files(d):
    fifo = d / "f.exr"
    os.mkfifo(fifo)
    (d / "dir.exr").mkdir()
    return {"fifo": fifo, "dev-zero": Path("/dev/zero"), "folder": d / "dir.exr"}


READERS = {
    "latlong2cube": lambda p, w, o: ["latlong2cube", p, "-o", o / "o.exr"],
    "cube2latlong": lambda p, w, o: ["cube2latlong", p, "-o", o / "o.exr"],
    "envcdf-build": lambda p, w, o: ["envcdf", "build", p, "-o", o / "o.envcdf"],
    "envcdf-info": lambda p, w, o: ["envcdf", "info", p],
    "render-ibl": lambda p, w, o: ["brdf-render", w / "lambert.brdf", *QUICK, "--ibl", p, "--export", o / "r"],
    "render-cdf": lambda p, w, o: ["brdf-render", w / "lambert.brdf", *QUICK, "--ibl", w / "cube.exr", "--mode",
                                   "env-is", "--cdf", p, "--export", o / "r"],
    "render-brdf": lambda p, w, o: ["brdf-render", p, *QUICK, "--export", o / "r"],
    "render-mesh": lambda p, w, o: ["brdf-render", w / "lambert.brdf", *QUICK, "--mesh", p, "--export", o / "r"],
    "brdf-compile": lambda p, w, o: ["brdf-compile", p, "-o", o / "o.brdfc"],
    "imgdiff": lambda p, w, o: ["imgdiff", w / "sky.exr", p],
}


@pytest.mark.parametrize("kind", ["fifo", "dev-zero", "folder"])
@pytest.mark.parametrize("reader", sorted(READERS))
def test_an_input_that_is_not_a_file_is_refused_at_once(tmp_path, work, reader, kind):
    src = tmp_path / "src"
    src.mkdir()
    out = tmp_path / "out"
    out.mkdir()
    path = not_files(src)[kind]
    args = READERS[reader](path, work, out)
    start = time.time()
    proc = call([tool(args[0]), *args[1:]], timeout=30)  # the old tools hung here: TimeoutExpired
    assert proc.returncode == (4 if reader == "imgdiff" else 1), proc.stderr
    one_line(proc, str(path), "is a folder" if kind == "folder" else "not a regular file")
    assert time.time() - start < scaled(20)
    assert list(out.iterdir()) == []


def test_a_fifo_with_a_writer_is_refused_not_read_twice(tmp_path, work):
    fifo = tmp_path / "f.exr"
    os.mkfifo(fifo)
    keep = os.open(fifo, os.O_RDWR | os.O_NONBLOCK)  # both ends held: an open for reading does not wait
    try:
        os.write(keep, (work / "sky.exr").read_bytes()[:32768])
        proc = call([tool("latlong2cube"), fifo, "-o", tmp_path / "o.exr"], timeout=30)
    finally:
        os.close(keep)
    assert proc.returncode == 1
    one_line(proc, "a fifo (named pipe), not a regular file")
    assert not (tmp_path / "o.exr").exists()


def test_a_file_one_may_not_read_says_so(tmp_path):
    if os.geteuid() != 0 or not shutil.which("setpriv"):
        pytest.skip("needs root to run a tool as another user")
    d = Path(os.environ.get("TMPDIR", "/tmp")) / f"unreadable-{os.getpid()}"
    d.mkdir(mode=0o777, exist_ok=True)
    try:
        os.chmod(d, 0o777)
        secret = d / "secret.exr"
        shutil.copy(SKY, secret)
        os.chmod(secret, 0)
        proc = subprocess.run(["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups", tool("latlong2cube"),
                               str(secret), "-o", str(d / "o.exr")], capture_output=True, text=True,
                              timeout=scaled(60), env={**os.environ, "HOME": "/"})
        if "Permission denied" in proc.stderr and "latlong2cube" not in proc.stderr:
            pytest.skip(f"the tool cannot be run as nobody here: {proc.stderr.strip()}")
        assert proc.returncode == 1
        one_line(proc, "secret.exr", "cannot open the image: Permission denied")
    finally:
        shutil.rmtree(d)


# ---- 4. header sizes checked before pixels ----

def address_sanitized(binary):
    return b"__asan_init" in Path(binary).read_bytes()


def small_address_space():
    if not address_sanitized(tool("latlong2cube")):
        resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))  # the old tools grew to 15 GB


HEADERS = {
    "huge.hdr": b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 200000\n",
    "huge.pfm": b"PF\n200000 100000\n-1.0\n",
    "big.hdr": b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4000 +X 8000\n",
    "big.pfm": b"PF\n8000 4000\n-1.0\n",
}


@pytest.mark.parametrize("name", sorted(HEADERS))
def test_a_header_larger_than_its_file_is_refused_before_reading(tmp_path, name):
    path = tmp_path / name
    path.write_bytes(HEADERS[name] + bytes(1000))
    start = time.time()
    proc = call([tool("latlong2cube"), path, "-o", tmp_path / "o.exr"], preexec_fn=small_address_space)
    assert time.time() - start < scaled(20)
    if name.startswith("huge"):  # 2e10 pixels: above the documented limit
        assert proc.returncode == 64, proc.stderr
        one_line(proc, str(path), "200000x100000", "input image pixels (width x height) limit", "--allow-huge")
    else:  # 3.2e7 pixels, within the limit, but 1000 bytes cannot hold them
        assert proc.returncode == 1, proc.stderr
        one_line(proc, str(path), "8000x4000", "bytes can hold")
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]


def address_space(mb):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (mb << 20, mb << 20))
    return apply


@pytest.fixture(scope="module")
def honest_maps(tmp_path_factory):
    """A 2048x1024 lat-long map as PFM (read through OpenImageIO) and as uncompressed EXR:
    files whose size honestly holds their pixels, 25 MB each."""
    d = tmp_path_factory.mktemp("honest")
    px = np.full((1024, 2048, 3), 0.5, np.float32)
    (d / "map.pfm").write_bytes(b"PF\n2048 1024\n-1.0\n" + px[::-1].tobytes())
    write_exr(d / "map.exr", px, {"compression": "none"})
    return d


# Each address-space limit, from too small to load anything to enough for all: the old
# tools hung in dlopen at 400 MB (log4cplus, under OpenImageIO, deadlocks when it cannot
# start its threads), aborted at 600 (std::bad_alloc on OpenImageIO's threads) and said
# "out of memory" naming no file at 300.
@pytest.mark.parametrize("command", ["latlong2cube-pfm", "latlong2cube-exr", "imgdiff-pfm"])
def test_out_of_memory_names_the_file_at_every_limit(tmp_path, honest_maps, command):
    if address_sanitized(tool("latlong2cube")):
        pytest.skip("an address-space limit cannot hold an AddressSanitizer build")
    name = "map.exr" if command.endswith("exr") else "map.pfm"
    src = honest_maps / name
    refused = 0
    for mb in [30, 50, 70, 90, 150, 200, 300, 400, 500, 600, 620, 650, 700, 800, 1000]:
        out = tmp_path / f"o{mb}.exr"
        args = ([tool("latlong2cube"), src, "-o", out, "--face-size", "256"] if command.startswith("latlong2cube")
                else [tool("imgdiff"), src, src])
        proc = call(args, timeout=60, preexec_fn=address_space(mb))
        if proc.returncode == 0:
            out.unlink(missing_ok=True)
            continue
        refused += 1
        assert proc.returncode == (4 if command.startswith("imgdiff") else 1), (mb, proc.stderr)
        line = one_line(proc, str(src))
        assert "out of memory" in line or "cannot map (Cannot allocate memory)" in line, (mb, line)
        assert not out.exists() and list(tmp_path.iterdir()) == [], mb
    assert refused > 0  # 30 MB holds none of it


# ---- 5. one NaN rule for every reader of maps ----

def test_cube2latlong_refuses_nan_texels_unless_sanitized(tmp_path, work):
    pixels, attrs = read_exr(work / "cube.exr")
    pixels[3, 4 * 8 + 2, 1] = np.nan
    pixels[5, 1, 0] = -1
    bad = tmp_path / "bad.exr"
    write_exr(bad, pixels, {k: v for k, v in attrs.items() if k.startswith("brdfibl:")})
    proc = run("cube2latlong", bad, "-o", tmp_path / "l.exr", check=False)
    assert proc.returncode == 1
    one_line(proc, str(bad), "NaN")
    assert not (tmp_path / "l.exr").exists()
    proc = run("cube2latlong", bad, "-o", tmp_path / "l.exr", "--sanitize")
    assert "set 2 NaN, Inf or negative channel values to zero" in proc.stderr
    out, _ = read_exr(tmp_path / "l.exr")
    assert np.all(np.isfinite(out)) and out.min() >= 0


# ---- 6. no NaN, Inf or absurd float option; readable bounds ----

@pytest.mark.parametrize("args", [
    ["--theta", "nan"], ["--theta", "inf"], ["-theta", "nan"], ["--exposure", "nan"], ["--phi", "1e40"],
    ["--phi", "-inf"], ["--mode", "convolution", "--level-tolerance", "nan"], ["--camera", "persp", "--fov", "nan"],
    ["--mode", "directional", "--light-irradiance", "inf"], ["--mesh", "plane", "--mesh-tilt", "1e30"],
])
def test_a_float_option_that_is_not_finite_is_refused(tmp_path, args):
    proc = run("brdf-render", LAMBERT, *QUICK, *args, "--export", tmp_path / "r", check=False)
    assert proc.returncode == 64, proc.stderr
    line = one_line(proc, args[-1])
    assert "not a finite number" in line or "float32 has no precision left" in line, line
    assert list(tmp_path.iterdir()) == []


def test_imgdiff_thresholds_refuse_inf_but_take_large_values(work):
    proc = run("imgdiff", work / "sky.exr", work / "sky.exr", "--fail", "inf", check=False)
    assert proc.returncode == 64
    one_line(proc, "--fail", "not a finite number")
    assert run("imgdiff", work / "sky.exr", work / "sky.exr", "--fail", "1e30").returncode == 0


@pytest.mark.parametrize("args,expected", [
    (["latlong2cube", "SKY", "-o", "OUT/c.exr", "--face-size", "0"], "--face-size: 0 is below the minimum 1"),
    (["envcdf", "sample", "CDF", "-o", "OUT/s.csv", "--count", "0"], "--count: 0 is below the minimum 1"),
    (["cube2latlong", "CUBE", "-o", "OUT/l.exr", "--width", "1"], "--width: 1 is below the minimum 2"),
    (["latlong2cube", "SKY", "-o", "OUT/c.exr", "--threads", "5000"], "--threads: 5000 is above the maximum 1024"),
    (["imgdiff", "SKY", "SKY", "--peak", "0"], "--peak: 0 is not positive"),
])
def test_range_errors_are_short_and_readable(tmp_path, work, args, expected):
    args = [a.replace("SKY", str(work / "sky.exr")).replace("CDF", str(work / "sky.envcdf"))
            .replace("CUBE", str(work / "cube.exr")).replace("OUT", str(tmp_path)) for a in args]
    proc = run(*args, check=False)
    assert proc.returncode == 64
    line = one_line(proc, expected)
    assert len(line) < 120, line


# ---- 7. every documented limit enforced ----

def test_the_convolution_definition_limit(tmp_path, work):
    start = time.time()
    proc = run("brdf-render", LAMBERT, *QUICK, "--ibl", work / "cube.exr", "--mode", "convolution",
               "--convolution-definition", "65", "--export", tmp_path / "r", check=False)
    assert proc.returncode == 64, proc.stderr
    one_line(proc, "--convolution-definition 65", "convolution definition (sub-samples per texel side) limit 64",
             "--allow-huge")
    assert time.time() - start < scaled(30) and list(tmp_path.iterdir()) == []
    run("brdf-render", LAMBERT, "--quiet", "--resolution", "2", "--ibl", work / "cube.exr", "--mode", "convolution",
        "--convolution-definition", "64", "--export", tmp_path / "r")


def test_every_limit_in_limits_hpp_has_a_test():
    """Each Limit declared in core/limits.hpp is named by a test that exceeds it."""
    header = (SOURCE_DIR / "libcommon" / "core" / "limits.hpp").read_text()
    quantities = [line.split('{"')[1].split('"')[0] for line in header.splitlines()
                  if "inline constexpr Limit" in line]
    tests = "".join(p.read_text() for p in (SOURCE_DIR / "tests" / "python").glob("test_faults*.py"))
    missing = [q for q in quantities if f"{q} limit" not in tests]
    assert not missing, missing


# ---- 8. damaged caches refused by checksum ----

def envcdf_flip(data, what):
    header = struct.unpack_from("<I", data, 12)[0]
    cell = header + 16 * 37  # some cell in the middle
    offset = {"header power": 41, "source name": 88, "alias cell": cell, "threshold": cell + 5,
              "probability": cell + 14, "last probability": len(data) - 1}[what]
    b = bytearray(data)
    b[offset] ^= 0x10
    return bytes(b)


@pytest.mark.parametrize("what", ["header power", "source name", "alias cell", "threshold", "probability",
                                  "last probability"])
def test_a_flipped_bit_in_an_envcdf_is_refused(tmp_path, work, what):
    bad = tmp_path / "bad.envcdf"
    bad.write_bytes(envcdf_flip((work / "sky.envcdf").read_bytes(), what))
    for cmd in (["envcdf", "info", bad], ["envcdf", "sample", bad, "--count", "8", "-o", tmp_path / "s.csv"],
                ["brdf-render", LAMBERT, *QUICK, "--ibl", work / "cube.exr", "--mode", "env-is", "--cdf", bad,
                 "--export", tmp_path / "r"]):
        proc = run(*cmd, check=False)
        assert proc.returncode == 1, (cmd, proc.stderr)
        one_line(proc, str(bad), "checksum does not match", "envcdf build")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.envcdf"]


def test_a_stale_envcdf_version_and_a_map_given_as_cdf(tmp_path, work):
    old = tmp_path / "old.envcdf"
    b = bytearray((work / "sky.envcdf").read_bytes())
    struct.pack_into("<I", b, 8, 2)
    old.write_bytes(bytes(b))
    proc = run("envcdf", "info", old, check=False)
    assert proc.returncode == 1
    one_line(proc, str(old), "format version 2, older", f"-o {old}")
    # A map where a distribution belongs: the hint must not be a command that overwrites the map.
    sky = tmp_path / "sky.exr"
    shutil.copy(work / "sky.exr", sky)
    proc = run("brdf-render", LAMBERT, *QUICK, "--ibl", sky, "--mode", "env-is", "--cdf", sky, "--export",
               tmp_path / "r", check=False)
    assert proc.returncode == 1
    line = one_line(proc, str(sky), "wrong magic", f"envcdf build {sky} -o {tmp_path / 'sky.envcdf'}")
    assert f"-o {sky}`" not in line and f"-o {sky} " not in line


def test_a_flipped_bit_in_the_tabulated_sampling_cache_is_refused(tmp_path):
    table = tmp_path / "lambert.binary"
    run("brdf-tabulate", LAMBERT, "-o", table, "--supersample", "1")
    args = [table, *QUICK, "--mode", "brdf-is", "--measured-sampling", "tabulated"]
    run("brdf-render", *args, "--export", tmp_path / "ok")
    cache = tmp_path / "lambert.binary.sampling"
    b = bytearray(cache.read_bytes())
    b[len(b) - 4 * 1000 + 1] ^= 0x01  # inside the last view's CDF, which nothing else checks
    cache.write_bytes(bytes(b))
    proc = run("brdf-render", *args, "--export", tmp_path / "bad", check=False)
    assert proc.returncode == 1, proc.stderr
    one_line(proc, str(cache), "checksum does not match", "rebuilds it")
    assert not list(tmp_path.glob("bad*"))


# ---- 9. two BRDFs of one name ----

def test_two_brdfs_of_one_name_are_refused(tmp_path, work):
    for sub in ("a", "b"):
        (tmp_path / sub).mkdir()
        shutil.copy(LAMBERT, tmp_path / sub / "lambert.brdf")
    proc = run("brdf-render", tmp_path / "a" / "lambert.brdf", tmp_path / "b" / "lambert.brdf", *QUICK, "--ibl",
               work / "cube.exr", "--export", tmp_path / "dup", check=False)
    assert proc.returncode == 64, proc.stderr
    one_line(proc, "dup-lambert.exr", "would be written twice", "a/lambert.brdf", "b/lambert.brdf")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a", "b"]


# ---- also weak ----

def test_an_unknown_option_is_named(tmp_path, work):
    proc = run("latlong2cube", "--frobnicate", work / "sky.exr", check=False)
    assert proc.returncode == 64
    one_line(proc, "unknown option --frobnicate")


# CLI11's own words, said plainly, in every tool (cli/tool_main): an option of another
# tool or subcommand, a mistyped subcommand, an option twice, a value of the wrong kind.
@pytest.mark.parametrize("args,what", [
    (["cube2latlong", "CUBE", "-o", "OUT/l.exr", "--face-size", "8"], "unknown option --face-size"),
    (["envcdf", "build", "CUBE", "-o", "OUT/c.envcdf", "--count", "5"], "unknown option --count"),
    (["imgdiff", "CUBE", "CUBE", "--diff-scale", "0"], "unknown option --diff-scale"),
    (["envcdf", "biuld", "CUBE", "-o", "OUT/c.envcdf"], "unknown subcommand biuld (give one of build, info"),
    (["latlong2cube", "SKY", "-o", "OUT/c.exr", "--face-size", "8", "--face-size", "16"],
     "--face-size is given more than once"),
    (["envcdf", "sample", "CDF", "--count", "1e3", "-o", "OUT/s.csv"], "--count: cannot read 1e3 as its value"),
    (["envmap-gen", "sky-sun", "--width", "63", "-o", "OUT/m.exr"], "--width must be even"),
])
def test_a_bad_command_line_is_said_plainly(tmp_path, work, args, what):
    where = {"OUT": str(tmp_path), "CUBE": str(work / "cube.exr"), "SKY": str(work / "sky.exr"),
             "CDF": str(work / "sky.envcdf")}
    for k, v in where.items():
        args = [a.replace(k, v) for a in args]
    proc = run(*args, check=False)
    assert proc.returncode == 64, proc.stderr
    one_line(proc, what)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("args", [
    ["brdf-compile", LAMBERT, "-o", "OUT/x.brdfc", "--param", "nosuch=1"],
    ["brdf-compile", LAMBERT, "-o", "OUT/x.brdfc", "--param", "albedo=abc"],
    ["brdf-tabulate", LAMBERT, "-o", "OUT/x.binary", "--supersample", "99"],
    ["envmap-gen", "nosuch", "-o", "OUT/x.exr"],
    ["envmap-gen", "sky-sun", "sky-sun", "-o", "OUT"],
])
def test_a_bad_command_line_exits_64(tmp_path, args):
    proc = run(*[str(a).replace("OUT", str(tmp_path)) for a in args], check=False)
    assert proc.returncode == 64, proc.stderr
    one_line(proc)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("args,what", [
    (["--mode", "uniform", "--mis-heuristic", "power"], "--mis-heuristic is for the mis mode"),
    (["--mode", "env-is", "--mis-sampling", "one-sample"], "--mis-sampling is for the mis mode"),
    (["--variance", "--export", "OUT/r.png"], "--variance writes PATH.variance.exr"),
    (["--time-budget", "0"], "--time-budget must be a positive number"),
    (["--fov", "30"], "--fov is for --camera persp"),
    (["--light-dir", "0,1,0"], "--light-dir is for the directional mode"),
    (["--measured-sampling", "tabulated"], "--measured-sampling is for measured BRDFs"),
    (["--error-log-schedule", "geometric"], "--error-log-schedule is for --error-log"),
    # each mode option refused in every other mode alike, the light's and mis's both ways
    (["--mode", "directional", "--mis-heuristic", "balance"], "--mis-heuristic is for the mis mode"),
    (["--mode", "convolution", "--mis-heuristic", "power"], "--mis-heuristic is for the mis mode"),
    (["--mode", "mis", "--light-dir", "0,1,0"], "--light-dir is for the directional mode"),
    (["--mode", "convolution", "--light-dir", "0,1,0"], "--light-dir is for the directional mode"),
    (["--exposure", "1", "--export", "OUT/r.exr"], "--exposure sets the brightness of the PNG"),
])
def test_an_option_that_would_do_nothing_is_refused(tmp_path, work, args, what):
    args = [a.replace("OUT", str(tmp_path)) for a in args]
    export = [] if "--export" in args else ["--export", str(tmp_path / "r")]
    proc = run("brdf-render", LAMBERT, *QUICK, "--ibl", work / "cube.exr", *args, *export, check=False)
    assert proc.returncode == 64, proc.stderr
    one_line(proc, what)
    assert list(tmp_path.iterdir()) == []


def test_exposure_is_taken_where_a_png_is_written(tmp_path, work):
    for export in ("r.png", "both"):
        run("brdf-render", LAMBERT, *QUICK, "--ibl", work / "cube.exr", "--exposure", "1", "--export", tmp_path / export)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["both.exr", "both.png", "r.png"]


def test_brdf_compile_refuses_measured_sampling_for_an_analytic_brdf(tmp_path):
    proc = run("brdf-compile", LAMBERT, "-o", tmp_path / "l.brdfc", "--measured-sampling", "tabulated", check=False)
    assert proc.returncode == 64
    one_line(proc, "--measured-sampling is for measured data")


def test_a_brdf_returning_negative_values_is_warned(tmp_path, work):
    neg = tmp_path / "negative.brdf"
    neg.write_text(LAMBERT.read_text().replace("return scale * albedo / PI;", "return -scale * albedo / PI;"))
    proc = run("brdf-render", neg, *QUICK, "--ibl", work / "cube.exr", "--mode", "uniform", "--background", "black",
               "--export", tmp_path / "n")
    assert "negative.brdf: warning:" in proc.stderr and "negative pixel values" in proc.stderr, proc.stderr
    proc = run("brdf-render", LAMBERT, *QUICK, "--ibl", work / "cube.exr", "--mode", "uniform", "--export",
               tmp_path / "p")
    assert "negative" not in proc.stderr


@pytest.mark.parametrize("command", ["cube2latlong", "latlong2cube"])
def test_exr_options_for_another_format_are_refused(tmp_path, work, command):
    src = work / ("cube.exr" if command == "cube2latlong" else "sky.exr")
    for option in (["--half"], ["--compression", "zip"]):
        proc = run(command, src, "-o", tmp_path / "l.hdr", *option, check=False)
        assert proc.returncode == 64, proc.stderr
        one_line(proc, f"{option[0]} is for an EXR output")
    assert list(tmp_path.iterdir()) == []


def test_the_value_scan_counts_each_bad_view_once(tmp_path):
    # f < 0 everywhere: every view is bad, in f and at the sampled L both, and the scan says so
    # once per view ("N of M views", N = M), not once per kind.
    neg = tmp_path / "negative.brdf"
    neg.write_text(LAMBERT.read_text().replace("return scale * albedo / PI;", "return -scale * albedo / PI;"))
    proc = run("brdf-compile", neg, "-o", tmp_path / "n.brdfc", "--check", check=False)
    assert proc.returncode != 0
    counts = re.findall(r"NaN, Inf or negative in (\d+) of (\d+) views", proc.stdout + proc.stderr)
    assert counts, proc.stdout + proc.stderr
    for bad, views in counts:
        assert int(bad) == int(views), counts


def test_several_brdfs_exported_to_a_typed_path_keep_its_extension(tmp_path, work):
    # --export x.exr with two BRDFs: x-lambert.exr and x-phong.exr (the name before the extension).
    run("brdf-render", LAMBERT, BRDFS / "phong.brdf", *QUICK, "--ibl", work / "cube.exr", "--export",
        tmp_path / "x.exr")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x-lambert.exr", "x-phong.exr"]

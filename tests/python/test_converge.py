"""brdf-render seen as it converges: checkpoints every N passes, SIGINT/SIGTERM
writing the image reached so far, a checkpoint that survives kill -9, and the
--preview window (under Xvfb, its pixels read back from the X screen)."""
import os
import shutil
import signal
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
import OpenImageIO as oiio
import pytest

from conftest import SOURCE_DIR, read_exr, run, scaled, tool

LAMBERT = SOURCE_DIR / "brdfs" / "lambert.brdf"
# Passes short enough to stop often, many enough that the render is still going when we stop it.
LONG = ["--resolution", "16", "--samples", "512", "--passes", "100000", "--allow-huge"]


def render_cmd(out, *args):
    return [tool("brdf-render"), str(LAMBERT), "--quiet", "--export", str(out), *map(str, args)]


def wait_for(path, proc, timeout=scaled(60)):
    end = time.time() + timeout
    while not Path(path).exists():
        assert proc.poll() is None, f"exited {proc.returncode} before {path} appeared: {proc.stderr.read()}"
        assert time.time() < end, f"{path} did not appear"
        time.sleep(0.005)


def rerender(tmp_path, passes, *args):
    """The same render stopped at `passes` by design: the random numbers are keyed by pass, so it must match."""
    out = tmp_path / f"again{passes}"
    run("brdf-render", LAMBERT, "--quiet", "--export", out, "--resolution", "16", "--samples", "512",
        "--passes", passes, *args)
    return read_exr(f"{out}.exr")


def test_checkpoint_survives_kill_9_valid_and_marked_incomplete(tmp_path):
    out = tmp_path / "r"
    proc = subprocess.Popen(render_cmd(out, *LONG, "--checkpoint-every", 3), stderr=subprocess.PIPE, text=True)
    wait_for(f"{out}.checkpoint.exr", proc)
    time.sleep(0.2)  # let a few more checkpoints replace it: one of them is what a kill interrupts
    proc.kill()
    proc.wait()
    assert proc.returncode == -signal.SIGKILL
    pixels, attrs = read_exr(f"{out}.checkpoint.exr")
    passes = int(attrs["brdfibl:passes"])
    assert passes % 3 == 0 and passes >= 3
    assert attrs["brdfibl:complete"] == "false" and attrs["brdfibl:incomplete"] == "checkpoint"
    assert attrs["brdfibl:passesPlanned"] == "100000" and attrs["brdfibl:spp"] == str(512 * passes)
    assert not Path(f"{out}.exr").exists() and not Path(f"{out}.png").exists()
    same, _ = rerender(tmp_path, passes)
    assert np.array_equal(pixels, same)


def test_final_image_is_complete_unchanged_by_checkpoints_and_the_checkpoint_goes(tmp_path):
    out = tmp_path / "r"
    run("brdf-render", LAMBERT, "--quiet", "--export", out, "--resolution", "16", "--samples", "512", "--passes", 4,
        "--checkpoint-every", 1)
    pixels, attrs = read_exr(f"{out}.exr")
    assert attrs["brdfibl:complete"] == "true" and attrs["brdfibl:passesPlanned"] == "4"
    assert "brdfibl:incomplete" not in attrs
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.exr", "r.png"]
    same, _ = rerender(tmp_path, 4)
    assert np.array_equal(pixels, same)


@pytest.mark.parametrize("sig,code,checkpoints", [(signal.SIGINT, 130, True), (signal.SIGTERM, 143, False)])
def test_signal_writes_the_image_so_far_marked_incomplete_and_exits_non_zero(tmp_path, sig, code, checkpoints):
    out = tmp_path / "r"
    extra = ["--checkpoint-every", 1] if checkpoints else []
    proc = subprocess.Popen(render_cmd(out, *LONG, *extra), stderr=subprocess.PIPE, text=True)
    if checkpoints:
        wait_for(f"{out}.checkpoint.exr", proc)  # rendering is under way
    else:
        time.sleep(1.5)
        assert proc.poll() is None and not Path(f"{out}.checkpoint.exr").exists()
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=scaled(60))
    assert proc.returncode == code, err
    name = signal.Signals(sig).name
    assert len(err.strip().splitlines()) == 1 and f"interrupted by {name}" in err and "checkpoint.exr" in err
    pixels, attrs = read_exr(f"{out}.checkpoint.exr")
    assert attrs["brdfibl:complete"] == "false" and attrs["brdfibl:incomplete"] == f"interrupted by {name}"
    passes = int(attrs["brdfibl:passes"])
    assert passes >= 1 and attrs["brdfibl:spp"] == str(512 * passes)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.checkpoint.exr"]
    same, _ = rerender(tmp_path, passes)
    assert np.array_equal(pixels, same)


@pytest.mark.parametrize("mode", ["uniform", "env-is", "brdf-is", "mis", "directional"])
def test_checkpoints_in_every_mode(tmp_path, mode):
    out = tmp_path / "r"
    proc = subprocess.Popen(render_cmd(out, *LONG, "--mode", mode, "--checkpoint-every", 2), stderr=subprocess.PIPE,
                            text=True)
    wait_for(f"{out}.checkpoint.exr", proc)
    proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=scaled(60))
    assert proc.returncode == 130
    pixels, attrs = read_exr(f"{out}.checkpoint.exr")
    assert attrs["brdfibl:mode"] == mode and attrs["brdfibl:complete"] == "false"
    same, _ = rerender(tmp_path, int(attrs["brdfibl:passes"]), "--mode", mode)
    assert np.array_equal(pixels, same)


# ---- --preview ----

def test_preview_without_a_display_is_one_clear_line(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    proc = subprocess.run(render_cmd(tmp_path / "r", "--resolution", "8", "--preview"), env=env,
                          capture_output=True, text=True, timeout=scaled(60))
    assert proc.returncode == 64
    assert len(proc.stderr.strip().splitlines()) == 1 and "--preview" in proc.stderr and "DISPLAY" in proc.stderr
    assert list(tmp_path.iterdir()) == []
    # DISPLAY naming no X server: also one line, naming --preview.
    proc = subprocess.run(render_cmd(tmp_path / "r", "--resolution", "8", "--preview"),
                          env={**env, "DISPLAY": ":987"}, capture_output=True, text=True, timeout=scaled(60))
    assert proc.returncode == 1
    assert len(proc.stderr.strip().splitlines()) == 1 and "--preview: no window on DISPLAY=:987" in proc.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.fixture
def xvfb():
    """A private X server (Xvfb picks a free display number and tells it on a pipe)."""
    if not shutil.which("Xvfb"):
        pytest.fail("Xvfb missing (scripts/install-deps.sh installs xvfb)")
    read, write = os.pipe()
    log = tempfile.TemporaryFile(mode="w+")  # Xvfb's own messages, for a capture that fails
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "160x120x24", "-nolisten", "tcp"],
                              pass_fds=[write], stdout=subprocess.DEVNULL, stderr=log)
    os.close(write)
    with os.fdopen(read) as f:
        number = f.readline().strip()
    assert number, "Xvfb did not start"
    env = {**os.environ, "DISPLAY": f":{number}"}
    XVFB_SERVERS[env["DISPLAY"]] = (server, log)
    yield env
    del XVFB_SERVERS[env["DISPLAY"]]
    server.terminate()
    server.wait()
    log.close()


# The xvfb fixture's servers by DISPLAY: (process, its log), so a failed capture can say whether
# the X server itself went away (seen once in CI, under load: "unable to open X server").
XVFB_SERVERS = {}


def screen_pixels(env, tmp_path):
    assert shutil.which("import"), "ImageMagick's import is missing (scripts/install-deps.sh installs imagemagick)"
    shot = tmp_path / "screen.png"
    for attempt in range(3):
        proc = subprocess.run(["import", "-window", "root", str(shot)], env=env, capture_output=True, text=True,
                              timeout=scaled(60))
        if proc.returncode == 0:
            return rgb(shot)
        time.sleep(0.2)
    server, log = XVFB_SERVERS.get(env["DISPLAY"], (None, None))
    state = "not ours" if server is None else f"Xvfb exit code {server.poll()}"
    if log:
        log.seek(0)
        state += ", its log: " + log.read()[-500:]
    raise AssertionError(f"import failed 3 times: {proc.stderr.strip()} ({state})")


def find(screen, image):
    """The offset where image appears on the screen, and the largest difference there."""
    h, w = image.shape[:2]
    best = None
    for y in range(screen.shape[0] - h + 1):
        windows = np.lib.stride_tricks.sliding_window_view(screen[y:y + h], (h, w, 3))[0, :, 0]  # (x, h, w, 3)
        d = np.abs(windows - image).max(axis=(1, 2, 3))
        x = int(np.argmin(d))
        if best is None or d[x] < best[0]:
            best = (int(d[x]), y, x)
    return best


def rgb(path):
    """8-bit RGB of an image file; ImageMagick writes a screen with only grey pixels as a one-channel PNG."""
    pixels = np.asarray(oiio.ImageBuf(str(path)).get_pixels(oiio.UINT8)).astype(int)
    return np.repeat(pixels, 3, axis=2) if pixels.shape[2] == 1 else pixels[:, :, :3]


def png_pixels(path):
    return rgb(path)


@pytest.mark.parametrize("mode", ["mis", "directional"])
def test_preview_window_shows_the_png_under_xvfb(tmp_path, xvfb, mode):
    out = tmp_path / "p"
    before = screen_pixels(xvfb, tmp_path)
    proc = subprocess.Popen([tool("brdf-render"), str(LAMBERT), "--export", str(out), "--resolution", "40x30",
                             "--samples", "64", "--passes", "3", "--exposure", "0.5", "--mode", mode, "--preview",
                             "--preview-hold"], env=xvfb, stderr=subprocess.PIPE, text=True)
    lines = []
    for line in proc.stderr:  # the notice comes once the outputs are written and the window holds the last pass
        lines.append(line)
        if "close the window" in line:
            break
    assert proc.poll() is None, "".join(lines)
    png = png_pixels(f"{out}.png")
    assert png.std() > 1  # an image with something in it, not a flat colour the screen could match by chance
    # The X server maps and exposes a new window asynchronously, and the hold redraws every 0.25 s:
    # under load the first screenshot can precede the first frame, so look again for a few seconds.
    deadline = time.monotonic() + scaled(10)
    while True:
        d, y, x = find(screen_pixels(xvfb, tmp_path), png)
        if d <= 1 or time.monotonic() > deadline:
            break
        time.sleep(0.25)
    proc.send_signal(signal.SIGTERM)  # ends the hold; the render itself was complete
    proc.communicate(timeout=scaled(60))
    assert proc.returncode == 0
    assert d <= 1, f"the window does not show the PNG (best offset {x},{y} differs by {d})"
    assert find(before, png)[0] > 1  # it was not there before the render
    _, attrs = read_exr(f"{out}.exr")
    assert attrs["brdfibl:complete"] == "true"


def test_preview_window_closes_by_itself_and_changes_nothing(tmp_path, xvfb):
    args = ["--resolution", "24", "--samples", "64", "--passes", "2"]
    proc = subprocess.run(render_cmd(tmp_path / "p", *args, "--preview"), env=xvfb, capture_output=True, text=True,
                          timeout=scaled(120))
    assert proc.returncode == 0, proc.stderr
    run("brdf-render", LAMBERT, "--quiet", "--export", tmp_path / "q", *args)
    assert np.array_equal(read_exr(tmp_path / "p.exr")[0], read_exr(tmp_path / "q.exr")[0])


def test_second_signal_ends_the_process_at_once(tmp_path):
    out = tmp_path / "r"
    # One pass of 2^20 samples on 32x32 pixels takes tens of seconds on llvmpipe: both signals land inside it.
    proc = subprocess.Popen(render_cmd(out, "--resolution", "32", "--mode", "brdf-is", "--samples", 1 << 20,
                                       "--passes", 2), stderr=subprocess.PIPE, text=True)
    time.sleep(1.5)
    assert proc.poll() is None
    proc.send_signal(signal.SIGINT)
    time.sleep(0.3)
    assert proc.poll() is None  # the first one waits for the pass
    start = time.time()
    proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=scaled(60))
    assert proc.returncode == -signal.SIGINT and time.time() - start < scaled(5)
    assert list(tmp_path.iterdir()) == []


def test_preview_shows_each_pass_as_it_comes(tmp_path, xvfb):
    """Screens captured during a 3-pass render each show the PNG of some pass count, a middle one among them."""
    args = ["--resolution", "40x30", "--samples", "16384", "--passes", "3"]  # ~0.5 s per pass on llvmpipe
    pngs = {}
    for p in (1, 2):
        run("brdf-render", LAMBERT, "--quiet", "--export", tmp_path / f"p{p}", *args[:4], "--passes", p)
        pngs[p] = png_pixels(tmp_path / f"p{p}.png")
    proc = subprocess.Popen(render_cmd(tmp_path / "p3", *args, "--preview"), env=xvfb, stderr=subprocess.PIPE,
                            text=True)
    before = screen_pixels(xvfb, tmp_path)
    screens = []
    while proc.poll() is None:
        screen = screen_pixels(xvfb, tmp_path)
        if not np.array_equal(screen, before):
            screens.append(screen)
        time.sleep(0.05)  # leave the render most of the CPU
    assert proc.returncode == 0, proc.stderr.read()
    pngs[3] = png_pixels(tmp_path / "p3.png")
    assert not np.array_equal(pngs[1], pngs[2]) and not np.array_equal(pngs[2], pngs[3])
    seen, offset = set(), None
    for screen in screens:
        for p, png in pngs.items():
            h, w = png.shape[:2]
            if offset is None and find(screen, png)[0] <= 1:
                offset = find(screen, png)[1:]
            if offset and np.abs(screen[offset[0]:offset[0] + h, offset[1]:offset[1] + w] - png).max() <= 1:
                seen.add(p)
                break
    assert seen & {1, 2}, f"no middle pass seen in {len(screens)} captures (seen: {sorted(seen)})"

"""Makefile.pipeline's progress on a terminal (scripts/pipeline-progress.sh): after
each render, renders made in this run against those missing when it started, the
time since then and what is left; nothing at all when stdout is not a terminal."""
import os
import pty
import re
import subprocess
import time

from conftest import BIN_DIR, SOURCE_DIR

PROGRESS = SOURCE_DIR / "scripts" / "pipeline-progress.sh"


def on_a_terminal(argv):
    """What argv prints with its stdout on a pseudo-terminal."""
    leader, follower = pty.openpty()
    proc = subprocess.Popen(argv, stdout=follower, stderr=subprocess.PIPE)
    os.close(follower)
    out = b""
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:  # the other end closed
            break
        if not chunk:
            break
        out += chunk
    os.close(leader)
    assert proc.wait(timeout=30) == 0, proc.stderr.read()
    return out.decode()


def test_progress_counts_this_runs_renders_and_estimates_what_is_left(tmp_path):
    scenes = tmp_path / "scenes" / "a@b@front"
    scenes.mkdir(parents=True)
    start = int(time.time()) - 100
    old = scenes / "old.stats.json"  # made by an earlier run: not counted
    old.write_text("[]")
    os.utime(old, (start - 50, start - 50))
    for name in ["mis-spp4", "mis-spp16"]:
        (scenes / f"{name}.stats.json").write_text("[]")
    line = on_a_terminal([str(PROGRESS), str(tmp_path / "scenes"), str(start), "8"]).strip()
    m = re.fullmatch(r"pipeline: 2/8 renders, 0:01:(\d\d) elapsed, about 0:0(\d):(\d\d) left", line)
    assert m, line
    elapsed = 60 + int(m.group(1))
    assert 100 <= elapsed <= 110
    assert int(m.group(2)) * 60 + int(m.group(3)) == elapsed * 6 // 2  # 6 left at 50 s each
    # More made than were missing (a stale result re-made): the total follows.
    assert on_a_terminal([str(PROGRESS), str(tmp_path / "scenes"), str(start), "1"]).startswith("pipeline: 2/2 renders")


def test_progress_is_silent_when_stdout_is_not_a_terminal(tmp_path):
    (tmp_path / "x.stats.json").write_text("[]")
    proc = subprocess.run([str(PROGRESS), str(tmp_path), str(int(time.time()) - 10), "3"], capture_output=True,
                          text=True)
    assert proc.returncode == 0 and proc.stdout == "" and proc.stderr == ""


def test_every_render_is_followed_by_its_progress_line(tmp_path):
    """In the plan, each render (references and checks too) is followed by the progress
    command, which counts against the renders whose stats files are missing."""
    proc = subprocess.run(["make", "--no-print-directory", "-f", str(SOURCE_DIR / "Makefile.pipeline"), "-C",
                           str(SOURCE_DIR), "-n", "report", "SCENES=smoke", "BRDFS=lambert", "RES=16", "SPP=4 16",
                           "TIMES=0.1", f"BIN={BIN_DIR}", "REBUILD=no", f"OUT={tmp_path}"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    renders = [i for i, line in enumerate(lines) if "brdf-render --quiet" in line]
    assert len(renders) == 4 * 3 + 2  # 4 modes x (2 rungs + 1 equal-time), the reference and its check
    for i in renders:
        after = next(line for line in lines[i + 1:] if not line.startswith("  "))  # past a continued command
        assert after.startswith(f"scripts/pipeline-progress.sh {tmp_path}/scenes "), after
        assert after.endswith(" 14"), after

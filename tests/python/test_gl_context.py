"""The headless OpenGL context every GL tool uses, on each platform this machine offers."""
import json
import os
import shutil
import subprocess

from conftest import run, scaled, tool


def test_gl_info_reports_a_41_core_context():
    info = json.loads(run("gl-info", "--json").stdout)
    assert tuple(int(x) for x in info["gl"].split(".")) >= (4, 1)
    assert info["platform"] in ("surfaceless", "device", "glfw")


def test_gl_platforms_surfaceless_device_and_glfw_under_xvfb():
    """Every context platform gives a 4.1+ core context here; GLFW needs an X display (Xvfb)."""
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    for platform in ["surfaceless", "device"]:
        out = subprocess.run([tool("gl-info"), "--json"], env={**env, "BRDFIBL_GL_PLATFORM": platform},
                             capture_output=True, text=True, timeout=scaled(120))
        assert out.returncode == 0, out.stderr
        assert json.loads(out.stdout)["platform"] == platform
    # Without a display, GLFW fails with a one-line error naming it.
    out = subprocess.run([tool("gl-info")], env={**env, "BRDFIBL_GL_PLATFORM": "glfw"},
                         capture_output=True, text=True, timeout=scaled(120))
    assert out.returncode == 1 and "glfw" in out.stderr and "DISPLAY" in out.stderr
    assert shutil.which("xvfb-run"), "xvfb-run missing (scripts/install-deps.sh installs xvfb)"
    out = subprocess.run(["xvfb-run", "-a", tool("gl-info"), "--json"], env={**env, "BRDFIBL_GL_PLATFORM": "glfw"},
                         capture_output=True, text=True, timeout=scaled(120))
    assert out.returncode == 0, out.stderr
    info = json.loads(out.stdout)
    assert info["platform"] == "glfw" and tuple(int(x) for x in info["gl"].split(".")) >= (4, 1)

"""brdf-compile end to end: the library passes --check, bad input is one line
with file and line and leaves no output, the cache is written atomically and
refused when stale, --list-params and --json."""
import json
import re
from pathlib import Path

import pytest

from conftest import SOURCE_DIR, run

BRDFS = sorted((SOURCE_DIR / "brdfs").glob("*.brdf"))
EXPECTED = {"lambert", "phong", "modified_phong", "blinn_phong", "ward", "ward_xy", "ggx", "beckmann",
            "cook_torrance", "ashikhmin_shirley", "oren_nayar", "disney"}


def test_library_is_complete():
    assert {p.stem for p in BRDFS} == EXPECTED


@pytest.mark.parametrize("brdf", BRDFS, ids=lambda p: p.stem)
def test_every_library_brdf_passes_check(brdf, tmp_path):
    out = tmp_path / (brdf.stem + ".brdfc")
    proc = run("brdf-compile", brdf, "--check", "-o", out)
    assert "PASS" in proc.stdout.splitlines()[-1], proc.stdout
    assert out.exists()
    text = brdf.read_text()
    assert "sampleBRDF" in text and "pdfBRDF" in text
    assert re.search(r"\b(1[6-9]\d\d|20\d\d)\b", text), "each file cites its paper with its year"


def lambert_variant(tmp_path, name, old, new):
    text = (SOURCE_DIR / "brdfs" / "lambert.brdf").read_text()
    assert old in text
    path = tmp_path / name
    path.write_text(text.replace(old, new))
    return path


def test_check_failure_exits_non_zero_and_writes_nothing(tmp_path):
    bad = lambert_variant(tmp_path, "half.brdf", "return max(dot(L, N), 0.0) / PI;",
                          "return 0.5 * max(dot(L, N), 0.0) / PI;")
    out = tmp_path / "half.brdfc"
    proc = run("brdf-compile", bad, "--check", "-o", out, check=False)
    assert proc.returncode == 2
    assert "FAIL" in proc.stdout
    assert not out.exists()
    assert list(tmp_path.iterdir()) == [bad]  # no temporary left behind


BAD_INPUTS = [
    ("analytic\n::begin parameters\nfloat a 0 1 2\n::end parameters\n", 3, "default 2 is outside [0, 1]"),
    ("analytc\n", 1, "the first line must be 'analytic'"),
    ("analytic\n::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n  return L * oops;\n}\n::end shader\n",
     4, "error"),
    ("analytic\n::begin shader\nfloat f() { return 1.0; }\n::end shader\n", 2, "no BRDF function"),
]


@pytest.mark.parametrize("text,line,what", BAD_INPUTS)
def test_bad_input_is_one_line_with_file_and_line(tmp_path, text, line, what):
    src = tmp_path / "bad.brdf"
    src.write_text(text)
    out = tmp_path / "bad.brdfc"
    proc = run("brdf-compile", src, "-o", out, check=False)
    assert proc.returncode != 0
    lines = proc.stderr.strip().splitlines()
    # One line per problem; a GLSL compile may report several, each at its .brdf line.
    assert len(lines) == 1 or what == "error", proc.stderr
    assert lines[0].startswith(f"brdf-compile: {src}:{line}: "), lines[0]
    assert all(l.startswith(f"{src}:") for l in lines[1:]), proc.stderr
    assert what in lines[0]
    assert not out.exists()


def test_missing_file_and_bad_params(tmp_path):
    proc = run("brdf-compile", tmp_path / "none.brdf", "-o", tmp_path / "x.brdfc", check=False)
    assert proc.returncode == 1 and "none.brdf: no such file" in proc.stderr
    ggx = SOURCE_DIR / "brdfs" / "ggx.brdf"
    proc = run("brdf-compile", ggx, "-o", tmp_path / "x.brdfc", "--param", "roughness=1", check=False)
    assert proc.returncode == 64 and "no parameter 'roughness'" in proc.stderr
    proc = run("brdf-compile", ggx, "-o", tmp_path / "x.brdfc", "--param", "alpha=7", check=False)
    line = next(i for i, l in enumerate(ggx.read_text().splitlines(), 1) if l.startswith("float alpha "))
    assert f"ggx.brdf:{line}: --param alpha=7: outside the range" in proc.stderr
    assert not (tmp_path / "x.brdfc").exists()


def test_list_params_and_json(tmp_path):
    disney = SOURCE_DIR / "brdfs" / "disney.brdf"
    table = run("brdf-compile", disney, "--list-params", "--param", "roughness=0.25").stdout
    assert "baseColor" in table and "color" in table
    row = next(l for l in table.splitlines() if l.startswith("roughness"))
    assert row.split() == ["roughness", "float", "0", "1", "0.5", "0.25"]
    params = json.loads(run("brdf-compile", disney, "--list-params", "--json").stdout)
    assert {p["name"]: p["type"] for p in params}["baseColor"] == "color"
    summary = json.loads(run("brdf-compile", SOURCE_DIR / "brdfs" / "lambert.brdf", "-o",
                             tmp_path / "l.brdfc", "--json").stdout)
    assert summary["provides"]["sampleBRDF"] > 0 and summary["default_sampling"] is False
    assert summary["provides"]["PI"] > 0


def test_cache_header_and_atomic_write(tmp_path):
    # Refusal of stale, truncated and wrong caches: tests/unit/brdf_cache_test.cpp.
    src = tmp_path / "l.brdf"
    src.write_text((SOURCE_DIR / "brdfs" / "lambert.brdf").read_text())
    out = tmp_path / "l.brdfc"
    run("brdf-compile", src, "-o", out, "--param", "scale=0.5")
    data = out.read_bytes()
    assert data[:8] == b"BRDFC\r\n\x1a" and int.from_bytes(data[8:12], "little") == 1
    assert int.from_bytes(data[12:20], "little") == len(data) - 28
    assert b"scale=0.5" in data
    assert sorted(p.name for p in tmp_path.iterdir()) == ["l.brdf", "l.brdfc"]


def test_user_names_never_collide_with_the_projects_shader_code(tmp_path):
    """A file may declare any name our render shaders use without the ibl_ prefix
    (the env sampler's and the random generator's among them): every mode still compiles."""
    src = tmp_path / "names.brdf"
    src.write_text("""analytic
::begin parameters
float albedo 0 1 0.5
::end parameters
::begin shader
struct EnvSample { float x; };
uniform int uEnvFaceSize;
float pcg4d(float x) { return x; }
float randomBlock(float x) { return x; }
float unitFloat(float x) { return x; }
float sampleEnv(float x) { return x; }
float pdfEnv(float x) { return x; }
float sqr(float x) { return x * x; }
vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)
{
    EnvSample e; e.x = pcg4d(randomBlock(unitFloat(sampleEnv(pdfEnv(albedo)))));
    return vec3(sqr(e.x)) / 3.14159265;
}
::end shader
""")
    out = tmp_path / "names.brdfc"
    proc = run("brdf-compile", src, "-o", out, "--json")
    modes = json.loads(proc.stdout)["modes"]
    assert out.exists()
    assert {"render/env-is.frag", "render/mis.frag", "render/uniform.frag", "render/brdf-is.frag"} <= set(modes)

"""brdf-render end to end: furnace, modes agreeing under real maps (z-test on
the variance images), a NumPy oracle from cube texels, orientation, seeds,
stiff BRDFs without NaN, and bad input. Images are small: llvmpipe is slow."""
import math
from pathlib import Path

import numpy as np
import pytest
from statistics import NormalDist

from conftest import (BLENDER_WORLDS, SOURCE_DIR, cube_directions, cube_solid_angles, face_direction, read_exr,
                      render, render_file, run, strip_faces, write_exr)

BRDFS = SOURCE_DIR / "brdfs"
ENVMAPS = SOURCE_DIR / "envmaps"
MC_MODES = ["uniform", "env-is", "brdf-is", "mis"]


def object_mask(pixels):
    return sphere_mask(pixels.shape[1], pixels.shape[0])[0]


def sphere_mask(w, h):
    """Object pixels of the default ortho camera, computed here from the conventions."""
    x = ((np.arange(w) + 0.5) / w * 2 - 1) * 1.1 * w / h
    y = -((np.arange(h) + 0.5) / h * 2 - 1) * 1.1
    xx, yy = np.meshgrid(x, y)
    return xx * xx + yy * yy < 1, xx, yy


# ---- furnace ----

@pytest.mark.parametrize("mode", MC_MODES)
def test_furnace_gives_the_albedo_on_every_object_pixel(tmp_path, mode):
    # Only brdf-is (cosine) is exact here; uniform has variance a^2/3 per sample: 2^20 samples keep 1e-3 at > 6 sigma.
    spp = ["--samples", "65536", "--passes", "16"] if mode != "brdf-is" else ["--samples", "4096"]
    pixels, attrs = render(tmp_path, "f", "lambert.brdf", "--ibl", ENVMAPS / "furnace.exr", "--mode", mode,
                           "--resolution", "8", "--param", "albedo=0.25,0.25,0.25", "--background",
                           "transparent", *spp)
    mask, _, _ = sphere_mask(8, 8)
    assert np.array_equal(object_mask(pixels), mask)
    assert np.all(np.abs(pixels[mask][:, :3] - 0.25) < 1e-3), pixels[mask][:, :3]
    assert attrs["brdfibl:nanCount"] == "0"


# ---- modes agree (z-test against a high-sample reference) ----

@pytest.fixture(scope="module")
def maps(tmp_path_factory):
    """The sun map and a real HDRI (courtyard, --sanitize: it has negative texels) as cubes with their cdfs."""
    tmp = tmp_path_factory.mktemp("maps")
    hdri = BLENDER_WORLDS / "courtyard.exr"
    out = {}
    for name, src, extra in [("sky-sun", ENVMAPS / "sky-sun.exr", []), ("courtyard", hdri, ["--sanitize"])]:
        if not src.exists():
            continue
        cube = tmp / f"{name}.exr"
        run("latlong2cube", src, "-o", cube, "--face-size", "64", *extra)
        run("envcdf", "build", cube, "-o", tmp / f"{name}.envcdf")
        out[name] = (cube, tmp / f"{name}.envcdf")
    return out


AGREE_BRDFS = [("lambert.brdf", []), ("ggx.brdf", ["--param", "alpha=0.1"]),
               ("ward.brdf", ["--param", "alpha=0.15", "--param", "anisotropy=0.8"])]


def z_test_pass_fraction(x, vx, ref, vref, mask, alpha=0.01):
    n = int(mask.sum()) * 3
    level = 1 - (1 - alpha) ** (1 / n)  # Sidak
    zc = NormalDist().inv_cdf(1 - level / 2)
    z = np.abs(x[mask][:, :3] - ref[mask][:, :3]) / np.sqrt(vx[mask] + vref[mask] + 1e-30)
    return np.mean(np.all(z < zc, axis=1))


@pytest.mark.parametrize("brdf,params", AGREE_BRDFS, ids=["lambert", "ggx", "ward"])
@pytest.mark.parametrize("env", ["courtyard", "sky-sun"])
def test_modes_converge_to_the_convolution(tmp_path, maps, env, brdf, params):
    # The reference is the convolution mode: noise-free (variance 0), so the z-test's
    # spread is the Monte Carlo image's own.
    if env not in maps:
        pytest.skip("blender-data is not installed")
    cube, cdf = maps[env]
    common = ["--ibl", cube, "--resolution", "24", "--variance", *params]
    ref, attrs = render(tmp_path, "ref", brdf, *common, "--mode", "convolution")
    vref, _ = read_exr(tmp_path / "ref.variance.exr")
    assert np.all(vref == 0) and attrs["brdfibl:convolutionComplete"] == "1"
    mask = object_mask(ref)
    # Uniform and brdf-is cannot find the sun map's 1e4-bright sun texels at test sample
    # counts (their sample variance would not show it yet), so that map tests env-is and mis.
    modes = MC_MODES if env == "courtyard" else ["env-is", "mis"]
    for mode in modes + ["mis-power", "mis-one-sample", "mis-auto"]:
        args = ["--mode", mode.split("-")[0] if mode.startswith("mis") else mode]
        if mode == "mis-power":
            args += ["--mis-heuristic", "power"]
        if mode == "mis-one-sample":
            args += ["--mis-sampling", "one-sample"]
        if mode == "mis-auto":
            args += ["--mis-env-fraction", "auto"]
        if mode.startswith("mis") or mode == "env-is":
            args += ["--cdf", cdf]
        # Enough samples that the glossy lobes' rare large values show in the sample
        # variance (at 1024 env-is under ggx still underestimates it: mean z -1.5).
        spp = "8192" if env == "courtyard" else "32768"  # the sun: a tail heavier still
        x, attrs = render(tmp_path, mode, brdf, *common, *args, "--samples", spp)
        vx, _ = read_exr(tmp_path / f"{mode}.variance.exr")
        assert attrs["brdfibl:nanCount"] == "0"
        frac = z_test_pass_fraction(x, vx, ref, vref, mask)
        assert frac >= 0.975, f"{mode}: only {frac:.3f} of object pixels pass the z-test against the convolution"


def test_mse_falls_as_one_over_spp(tmp_path, maps):
    if "courtyard" not in maps:
        pytest.skip("blender-data is not installed")
    cube, cdf = maps["courtyard"]
    common = ["--ibl", cube, "--cdf", cdf, "--resolution", "24", "--mode", "env-is", "--param", "alpha=0.1"]
    ref, _ = render(tmp_path, "ref", "ggx.brdf", *common, "--samples", "65536", "--seed", "7")
    mask = object_mask(ref)
    # Mean over 4 seeds: env-is under GGX has a heavy tail, and one image's MSE at 64 spp
    # scatters by 3x between seeds (with the previous per-pixel sampling as with the lists).
    mse = []
    for spp in (64, 256, 1024):
        per_seed = []
        for seed in range(4):
            x, _ = render(tmp_path, f"x{spp}", "ggx.brdf", *common, "--samples", str(spp), "--seed", str(seed))
            per_seed.append(np.mean((x[mask][:, :3] - ref[mask][:, :3]) ** 2))
        mse.append(np.mean(per_seed))
    for a, b in zip(mse, mse[1:]):
        assert 2.5 < a / b < 6.5, mse


# ---- an independent oracle from the cube texels ----

def test_numpy_oracle_from_cube_texels(tmp_path):
    # A strip cube of face size 16 made here; lambert under it, integrated over
    # 4x4 sub-points per texel (the cosine varies inside a texel) in NumPy.
    f = 16
    rng = np.random.default_rng(3)
    faces = rng.uniform(0.0, 2.0, size=(6, f, f, 3)).astype(np.float32)
    faces[2] *= 4  # a brighter +Y face
    strip = np.concatenate(list(faces), axis=1)
    cube = tmp_path / "cube.exr"
    write_exr(cube, strip, {"brdfibl:cubeLayout": "strip", "brdfibl:faceOrder": "+X -X +Y -Y +Z -Z"})
    pixels, _ = render(tmp_path, "r", "lambert.brdf", "--ibl", cube, "--resolution", "16", "--mode", "mis",
                       "--samples", "65536", "--variance", "--param", "albedo=0.5,0.5,0.5")
    var, _ = read_exr(tmp_path / "r.variance.exr")
    assert np.array_equal(strip_faces(read_exr(cube)[0]), faces)
    # k x k sub-texels per texel, each with its exact solid angle.
    k = 4
    s = (np.arange(f * k) + 0.5) / (f * k) * 2 - 1
    a, b = np.meshgrid(s, s)
    sub_angles = cube_solid_angles(f * k)  # exact, corner formula
    dirs, weights, radiance = [], [], []
    for face in range(6):
        d = np.stack(face_direction(face, a, b), axis=-1)
        dirs.append((d / np.linalg.norm(d, axis=-1, keepdims=True)).reshape(-1, 3))
        weights.append(sub_angles.reshape(-1))
        radiance.append(np.repeat(np.repeat(faces[face], k, axis=0), k, axis=1).reshape(-1, 3))
    dirs, weights, radiance = map(np.concatenate, (dirs, weights, radiance))
    assert abs(weights.sum() - 4 * np.pi) < 1e-6
    mask, xx, yy = sphere_mask(16, 16)
    checked = 0
    for j, i in [(8, 8), (3, 8), (8, 2), (12, 11), (5, 4)]:
        assert mask[j, i]
        n = np.array([xx[j, i], yy[j, i], math.sqrt(1 - xx[j, i] ** 2 - yy[j, i] ** 2)])
        cos = np.maximum(dirs @ n, 0)
        expected = (0.5 / np.pi) * (radiance * (cos * weights)[:, None]).sum(axis=0)
        tol = 5 * np.sqrt(var[j, i]) + 2e-3 * expected
        assert np.all(np.abs(pixels[j, i, :3] - expected) < tol), (j, i, pixels[j, i, :3], expected)
        checked += 1
    assert checked == 5


# ---- orientation ----

def axis_colours():
    # envmaps/orientation.exr at the six axes: +X red, -X cyan, +Y green, -Y magenta, +Z blue, -Z yellow.
    return {"+X": (1, 0, 0), "-X": (0, 1, 1), "+Y": (0, 1, 0), "-Y": (1, 0, 1), "+Z": (0, 0, 1), "-Z": (1, 1, 0)}


@pytest.mark.parametrize("theta,phi,expect", [
    (0, 0, {"centre": "+Z", "right": "+X", "left": "-X", "top": "+Y", "bottom": "-Y"}),
    # L'(w) = L(Ry(-90) w): world +X shows the map's +Z, world +Z the map's -X.
    (0, 90, {"centre": "-X", "right": "+Z", "left": "-Z", "top": "+Y", "bottom": "-Y"}),
    # L'(w) = L(Rx(-90) w): world +Y shows the map's -Z, world +Z the map's +Y.
    (90, 0, {"centre": "+Y", "right": "+X", "left": "-X", "top": "-Z", "bottom": "+Z"}),
])
def test_mirror_sphere_shows_the_axis_colours(tmp_path, theta, phi, expect):
    pixels, _ = render(tmp_path, "o", "ggx.brdf", "--ibl", ENVMAPS / "orientation.exr", "--mode", "brdf-is",
                       "--param", "alpha=0.001", "--param", "f0=1", "--resolution", "45", "--samples", "16",
                       "--theta", str(theta), "--phi", str(phi))
    # A mirror at N reflects V = +Z to 2 (N.V) N - V: N at 45 degrees reflects an axis.
    r = 1 / math.sqrt(2)
    where = {"centre": (0, 0), "right": (r, 0), "left": (-r, 0), "top": (0, r), "bottom": (0, -r)}
    colours = axis_colours()
    for place, axis in expect.items():
        x, y = where[place]
        i = int((x / 1.1 + 1) / 2 * 45)
        j = int((1 - (y / 1.1 + 1) / 2) * 45)
        got = pixels[j, i, :3]
        nearest = min(colours, key=lambda k: np.sum((np.array(colours[k]) - got) ** 2))
        assert nearest == axis, (place, got, nearest, axis)


# ---- seeds ----

def test_same_seed_same_bits_other_seed_other_noise(tmp_path):
    args = ["--mode", "mis", "--resolution", "32", "--samples", "16", "--passes", "2"]
    a, _ = render(tmp_path, "a", "ggx.brdf", *args, "--seed", "5")
    b, _ = render(tmp_path, "b", "ggx.brdf", *args, "--seed", "5")
    c, _ = render(tmp_path, "c", "ggx.brdf", *args, "--seed", "6")
    assert a.tobytes() == b.tobytes()
    mask = object_mask(a)
    assert np.mean(a[mask][:, :3] != c[mask][:, :3]) > 0.9


def test_passes_add_up_to_their_samples(tmp_path):
    _, attrs = render(tmp_path, "p", "lambert.brdf", "--mode", "env-is", "--resolution", "8", "--samples", "4",
                      "--passes", "3", png=True)
    assert attrs["brdfibl:spp"] == "12" and attrs["brdfibl:passes"] == "3"
    for key in ["mode", "renderSeconds", "totalSeconds", "brdf", "brdfHash", "parameters", "environment",
                "environmentHash", "theta", "phi", "seed", "nanCount", "glRenderer"]:
        assert f"brdfibl:{key}" in attrs, key
    assert Path(tmp_path / "p.png").exists()


def test_verbose_times_the_load_steps_and_keeps_the_image(tmp_path):
    # --verbose: one line per load step, in load order (bench/envcdf_checksum.sh reads the
    # distribution's and the upload's); the image is the same bits as without it.
    import re
    cube, cdf = tmp_path / "cube.exr", tmp_path / "cube.envcdf"
    run("latlong2cube", ENVMAPS / "sky-sun.exr", "-o", cube, "--face-size", "16")
    run("envcdf", "build", cube, "-o", cdf)
    args = ["--mode", "env-is", "--ibl", cube, "--cdf", cdf, "--resolution", "8", "--samples", "2"]
    proc, exr = render_file(tmp_path, "v", "lambert.brdf", *args, "--verbose")
    steps = re.findall(r"^brdf-render: +[0-9.]+ s  (.*)  \(cpu [0-9.]+ s\)$", proc.stderr, re.M)
    assert steps == ["read the BRDFs, the mesh and any reference", f"read {cube}",
                     f"loaded {cdf} (checksum and aliases checked)", "opened the GL context",
                     "uploaded the environment (cube and table) to GL textures"], proc.stderr
    quiet, plain = render_file(tmp_path, "q", "lambert.brdf", *args)
    assert quiet.stderr == ""
    assert read_exr(exr)[0].tobytes() == read_exr(plain)[0].tobytes()


# ---- stiff cases ----

@pytest.fixture(scope="module")
def black_map(tmp_path_factory):
    path = tmp_path_factory.mktemp("black") / "black.exr"
    write_exr(path, np.zeros((32, 64, 3), np.float32))
    return path


@pytest.fixture(scope="module")
def sun_1e8_map(tmp_path_factory):
    """A sky of 1 with a 2x2-texel sun of 1e8 (lat-long 128x64, 30 degrees above the horizon toward -Z)."""
    path = tmp_path_factory.mktemp("sun1e8") / "sun1e8.exr"
    sky = np.ones((64, 128, 3), np.float32)
    sky[20:22, 63:65] = 1e8
    write_exr(path, sky)
    return path


@pytest.mark.parametrize("brdf,params", [("ggx.brdf", ["alpha=0.001"]), ("phong.brdf", ["n=1000000"]),
                                         ("ward.brdf", ["alpha=0.001"])], ids=["ggx", "phong", "ward"])
@pytest.mark.parametrize("env", ["sky-sun", "black", "sun-1e8"])
def test_stiff_cases_have_no_nan(tmp_path, black_map, sun_1e8_map, brdf, params, env):
    ibl = {"sky-sun": ENVMAPS / "sky-sun.exr", "black": black_map, "sun-1e8": sun_1e8_map}[env]
    for mode in MC_MODES + ["directional"]:
        x, attrs = render(tmp_path, mode, brdf, "--ibl", ibl, "--mode", mode, "--resolution", "48",
                          "--samples", "64", *sum((["--param", p] for p in params), []))
        assert attrs["brdfibl:nanCount"] == "0", mode
        assert np.all(np.isfinite(x)), mode
        if env == "black" and mode != "directional":
            assert np.all(x[object_mask(x)][:, :3] == 0), mode


# ---- bad input ----

def test_bad_input_is_one_line_and_no_output(tmp_path, maps):
    out = tmp_path / "bad"
    other_cdf = maps["sky-sun"][1]
    tmp_cdf = tmp_path / "comp.envcdf"
    run("envcdf", "build", ENVMAPS / "furnace.exr", "-o", tmp_cdf, "--mis-compensation")
    nopdf = tmp_path / "nopdf.brdf"
    nopdf.write_text("analytic\n::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) "
                     "{ return vec3(0.3); }\nvec3 sampleBRDF(vec2 u, vec3 V, vec3 N, vec3 X, vec3 Y, out float pdf)"
                     " { pdf = 1.0; return N; }\n::end shader\n")
    cases = [
        ["lambert.brdf", "--mode", "nonsense"],
        ["missing.brdf"],
        ["lambert.brdf", "--ibl", tmp_path / "missing.exr"],
        ["lambert.brdf", "--mode", "env-is", "--ibl", ENVMAPS / "studio.exr", "--cdf", other_cdf],
        ["lambert.brdf", "--mode", "env-is", "--ibl", ENVMAPS / "furnace.exr", "--cdf", tmp_cdf],
        [nopdf, "--mode", "mis"],
        ["lambert.brdf", "--samples", "0"],
        ["lambert.brdf", "--samples", "-3"],
        ["lambert.brdf", "--passes", "0"],
        ["lambert.brdf", "--resolution", "100000"],
        ["lambert.brdf", "--resolution", "0x5"],
        ["lambert.brdf", "--mis-env-fraction", "1.5"],
        ["lambert.brdf", "--mis-env-fraction", "-0.25"],
        ["lambert.brdf", "--mis-env-fraction", "half"],
        ["lambert.brdf", "--mode", "env-is", "--mis-env-fraction", "0.25"],
        ["lambert.brdf", "--ibl", BLENDER_WORLDS / "courtyard.exr"] if BLENDER_WORLDS.exists() else None,
    ]
    for case in filter(None, cases):
        brdf = case[0] if isinstance(case[0], Path) else BRDFS / case[0]
        proc = run("brdf-render", brdf, *case[1:], "--export", out, "--quiet",
                   check=False)
        assert proc.returncode != 0, case
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("brdf-render: "), (case, proc.stderr)
        assert not list(tmp_path.glob("bad*")), case


def test_seed_aliases(tmp_path):
    out = tmp_path / "alias"
    run("brdf-render", BRDFS / "lambert.brdf", "-rendering", "env-is", "-resolution", "8", "-samples", "4",
        "-passes", "2", "-theta", "10", "-phi", "20", "-export", out, "-ibl", ENVMAPS / "studio.exr", "--quiet")
    _, attrs = read_exr(f"{out}.exr")
    assert attrs["brdfibl:mode"] == "env-is" and attrs["brdfibl:spp"] == "8"
    assert float(attrs["brdfibl:theta"]) == 10 and float(attrs["brdfibl:phi"]) == 20


# ---- step 4: error log, time budget, stats ----

def test_error_log_time_budget_and_stats(tmp_path):
    import json
    ref = tmp_path / "ref"
    run("brdf-render", BRDFS / "ggx.brdf", "--resolution", "32", "--samples", "8192", "--export", ref, "--quiet")
    out = tmp_path / "t"
    run("brdf-render", BRDFS / "ggx.brdf", "--resolution", "32", "--samples", "16", "--passes", "6", "--export", out,
        "--reference", f"{ref}.exr", "--error-log", tmp_path / "log.csv", "--stats", tmp_path / "s.json", "--quiet")
    rows = (tmp_path / "log.csv").read_text().splitlines()
    assert rows[0] == "pass,spp,seconds,mse,relmse,nan_count,sampler" and len(rows) == 7
    assert all(r.endswith(",random") for r in rows[1:])
    values = [r.split(",") for r in rows[1:]]
    assert [int(v[1]) for v in values] == [16, 32, 48, 64, 80, 96]
    mse = [float(v[3]) for v in values]
    assert mse[-1] < mse[0] / 3  # ~1/spp: 6x the samples
    stats = json.loads((tmp_path / "s.json").read_text())
    assert stats[0]["spp"] == 96 and stats[0]["passes"] == 6 and stats[0]["nan_count"] == 0
    # The pass that crosses the budget is the last one.
    _, attrs = render(tmp_path, "tb", "ggx.brdf", "--resolution", "32", "--samples", "64", "--passes", "100000",
                      "--time-budget", "0.2")
    passes = int(attrs["brdfibl:passes"])
    assert 1 <= passes < 100000 and int(attrs["brdfibl:spp"]) == 64 * passes
    assert float(attrs["brdfibl:renderSeconds"]) >= 0.2
    # A reference of another size: an error, and no output.
    proc = run("brdf-render", BRDFS / "ggx.brdf", "--resolution", "16", "--export", tmp_path / "bad",
               "--reference", f"{ref}.exr", "--error-log", tmp_path / "bad.csv", check=False)
    assert proc.returncode != 0 and not list(tmp_path.glob("bad*"))


def test_perspective_camera_furnace_and_silhouette(tmp_path):
    # From (0, 0, d), d = 1.1 / tan(fov / 2), the sphere covers the pixels whose ray
    # passes within 1 of the origin; in the furnace each shows the albedo (brdf-is is exact).
    fov, n = 40.0, 32
    pixels, attrs = render(tmp_path, "p", "lambert.brdf", "--ibl", ENVMAPS / "furnace.exr", "--camera", "persp",
                           "--fov", str(fov), "--mode", "brdf-is", "--resolution", str(n), "--samples", "64",
                           "--background", "transparent", "--param", "albedo=0.5,0.5,0.5")
    d = 1.1 / math.tan(math.radians(fov) / 2)
    _, xx, yy = sphere_mask(n, n)
    rays = np.stack([xx, yy, -d * np.ones_like(xx)], axis=-1)
    rays /= np.linalg.norm(rays, axis=-1, keepdims=True)
    o = np.array([0, 0, d])
    b = rays @ o
    hit = b * b - (d * d - 1) > 0
    assert np.array_equal(pixels[..., 3] > 0, hit)
    assert np.all(np.abs(pixels[hit][:, :3] - 0.5) < 1e-3)
    assert attrs["brdfibl:camera"].startswith("persp")
    assert run("brdf-render", BRDFS / "lambert.brdf", "--camera", "persp", "--fov", "180", "--export",
               tmp_path / "bad", check=False).returncode != 0


def test_compiled_brdf_with_param_override(tmp_path):
    brdfc = tmp_path / "g.brdfc"
    run("brdf-compile", BRDFS / "ggx.brdf", "-o", brdfc)
    out = tmp_path / "gc"
    run("brdf-render", brdfc, "--param", "alpha=0.2", "--resolution", "16", "--samples", "8", "--export", out,
        "--quiet")
    _, attrs = read_exr(f"{out}.exr")
    assert "alpha=0.2 " in attrs["brdfibl:parameters"] and attrs["brdfibl:brdf"].endswith("ggx.brdf")


def test_error_log_geometric_schedule(tmp_path):
    ref = tmp_path / "ref"
    run("brdf-render", BRDFS / "lambert.brdf", "--resolution", "8", "--samples", "256", "--export", ref, "--quiet")
    run("brdf-render", BRDFS / "lambert.brdf", "--resolution", "8", "--samples", "2", "--passes", "11", "--export",
        tmp_path / "t", "--reference", f"{ref}.exr", "--error-log", tmp_path / "log.csv", "--error-log-schedule",
        "geometric", "--quiet")
    rows = (tmp_path / "log.csv").read_text().splitlines()[1:]
    assert [int(r.split(",")[0]) for r in rows] == [1, 2, 4, 8, 11]


# ---- directional light ----

def test_directional_light_direction_and_irradiance(tmp_path):
    # Lambert of albedo a under irradiance E from l: a / pi * E * max(N.l, 0), N the sphere point.
    a, e, l = 0.5, 2.0, np.array([-1.0, 2.0, 0.5])
    pixels, attrs = render(tmp_path, "d", "lambert.brdf", "--mode", "directional", "--resolution", "32",
                           "--light-dir", "-1,2,0.5", "--light-irradiance", str(e), "--param",
                           "albedo=0.5,0.5,0.5", "--background", "black")
    mask, xx, yy = sphere_mask(32, 32)
    n = np.stack([xx, yy, np.sqrt(np.clip(1 - xx * xx - yy * yy, 0, None))], axis=-1)
    expect = a / math.pi * e * np.clip(n @ (l / np.linalg.norm(l)), 0, None)
    assert np.max(np.abs(pixels[mask][:, 0] - expect[mask])) < 1e-4
    assert attrs["brdfibl:lightIrradiance"] == "2"
    assert [float(v) for v in attrs["brdfibl:lightDirection"].split(",")] == [-1, 2, 0.5]
    for bad in (["--light-dir", "0,0,0"], ["--light-dir", "1,2"], ["--light-irradiance", "-1"]):
        proc = run("brdf-render", BRDFS / "lambert.brdf", "--mode", "directional", *bad, "--export",
                   tmp_path / "bad", check=False)
        assert proc.returncode != 0 and len(proc.stderr.strip().splitlines()) == 1, bad
        assert not list(tmp_path.glob("bad*"))


# ---- two-sample mis with an odd sample count ----

@pytest.fixture(scope="module")
def studio_cube(tmp_path_factory):
    cube = tmp_path_factory.mktemp("studio") / "studio.exr"
    run("latlong2cube", ENVMAPS / "studio.exr", "-o", cube, "--face-size", "32")
    return cube


@pytest.mark.parametrize("spp,heuristic,fraction,sampling", [
    (3, "balance", "0.5", "two-sample"), (3, "power", "0.5", "two-sample"), (1, "balance", "0.5", "two-sample"),
    (4, "balance", "0.25", "two-sample"), (8, "power", "0.875", "two-sample"), (4, "balance", "0.125", "one-sample")])
def test_mis_with_any_allocation_is_unbiased_with_a_valid_variance(tmp_path, studio_cube, spp, heuristic, fraction,
                                                                   sampling):
    # Two-sample: n_env = ceil(F N), n_brdf = N - n_env per pass (N = 3, F = 1/2: 2 and 1;
    # N = 1: env only; N = 4, F = 1/4: 1 and 3; N = 8, F = 7/8: 7 and 1); one-sample picks
    # the environment with probability F. Many passes, 6 seeds, against a high-sample
    # reference. Unbiased: the summed error over all pixels,
    # channels and seeds is within 4 of its standard deviation from the variance
    # images (weights from c = 1/2 instead of the actual counts give z ~ 140 here).
    # Valid variance: the spread of the seeds matches the variance images.
    # Lambert keeps the sample values bounded, so 6 seeds measure the spread well.
    common = ["--ibl", studio_cube, "--resolution", "16", "--variance", "--mis-heuristic", heuristic,
              "--background", "black"]
    ref, _ = render(tmp_path, "ref", "lambert.brdf", *common, "--samples", "16384", "--seed", "5")
    common += ["--mis-env-fraction", fraction, "--mis-sampling", sampling]
    vref, _ = read_exr(tmp_path / "ref.variance.exr")
    mask = object_mask(ref)
    values, variances = [], []
    for seed in range(6):
        x, attrs = render(tmp_path, f"x{seed}", "lambert.brdf", *common, "--samples", str(spp), "--passes",
                          str(300 // spp), "--seed", str(seed + 11))
        vx, _ = read_exr(tmp_path / f"x{seed}.variance.exr")
        assert attrs["brdfibl:spp"] == str(spp * (300 // spp)) and attrs["brdfibl:nanCount"] == "0"
        assert float(attrs["brdfibl:misEnvFraction"]) == float(fraction)
        if sampling == "two-sample":
            assert int(attrs["brdfibl:misEnvSamplesPerPass"]) == math.ceil(float(fraction) * spp)
        values.append(x[mask][:, :3])
        variances.append(vx[mask])
    values, variances = np.stack(values), np.stack(variances)
    z = (values - ref[mask][:, :3]).sum() / math.sqrt((variances + vref[mask]).sum())
    assert abs(z) < 4, z
    ratio = values.var(axis=0, ddof=1).mean() / variances.mean()
    assert 0.8 < ratio < 1.25, ratio


# ---- mis allocation: --mis-env-fraction auto ----

def test_auto_env_fraction_follows_the_scene_and_keeps_the_seed(tmp_path, sun_1e8_map):
    # Nearly all the power in a 2x2-texel sun under a diffuse BRDF: environment samples
    # find it, BRDF samples almost never do, so the probe must give the environment the
    # larger share. A constant map under a glossy lobe: the environment's samples are
    # uniform over the sphere, the BRDF's are far better, even at 3x their cost per sample (the
    # model is given: the driver's stored one would move the sun's choice with its calibration).
    # (On the studio map the probe's curve is flat from 1/16 to 1/2 at GGX 0.05, and the
    # cheaper environment samples win there.)
    fractions = {}
    for name, brdf, args in [("sun", "lambert.brdf", ["--ibl", sun_1e8_map]),
                             ("glossy", "ggx.brdf", ["--ibl", ENVMAPS / "furnace.exr", "--param", "alpha=0.05"])]:
        x, attrs = render(tmp_path, name, brdf, *args, "--resolution", "24", "--samples", "64",
                          "--mis-env-fraction", "auto", "--mis-cost", "3")
        assert attrs["brdfibl:misAllocation"] == "auto"
        probe = [tuple(map(float, e.split(":"))) for e in attrs["brdfibl:misProbe"].split()]
        assert [f for f, _ in probe] == [1 / 16, 1 / 8, 1 / 4, 1 / 2, 3 / 4, 7 / 8, 15 / 16]
        chosen = float(attrs["brdfibl:misEnvFraction"])
        model = attrs["brdfibl:misCostModel"]  # "env=1 brdf=3 env-is=1 brdf-is=3 (--mis-cost)"
        cost = dict((k, float(v)) for k, v in (e.split("=") for e in model.split(" (")[0].split()))
        assert model.endswith("(--mis-cost)") and cost["brdf"] == 3, model
        assert cost["env"] > 0 and cost["brdf"] > 0, cost
        # The least relative variance x cost per sample (the fixed model's), i.e. the best efficiency.
        score = [(f, v * (f * cost["env"] + (1 - f) * cost["brdf"])) for f, v in probe]
        assert chosen == min(score, key=lambda e: e[1])[0], (chosen, score)
        assert int(attrs["brdfibl:misEnvSamplesPerPass"]) == math.ceil(chosen * 64)
        assert 0 < float(attrs["brdfibl:misProbeSeconds"]) <= float(attrs["brdfibl:renderSeconds"])
        fractions[name] = chosen
        again, _ = render(tmp_path, name + "2", brdf, *args, "--resolution", "24", "--samples", "64",
                          "--mis-env-fraction", "auto", "--mis-cost", "3")
        assert np.array_equal(x, again)  # the probe depends on the seed, not on timing
    assert fractions["sun"] >= 0.75 and fractions["glossy"] <= 0.25, fractions

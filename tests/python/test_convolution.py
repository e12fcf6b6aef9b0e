"""brdf-render --mode convolution: furnace, an independent NumPy oracle under a
real HDRI, aliasing of near-mirror lobes and definition auto, the luminance
order, --level auto, pass-count invariance, partial sums, bad input. The
Monte Carlo modes' z-test against the convolution is in test_render.py.
Small images and cubes: llvmpipe does ~200 M texel evaluations per second."""
import math

import numpy as np
import pytest

from conftest import (BLENDER_WORLDS, SOURCE_DIR, cube_directions, cube_solid_angles, face_direction, read_exr,
                      render, run, write_exr)

BRDFS = SOURCE_DIR / "brdfs"
ENVMAPS = SOURCE_DIR / "envmaps"
CUBE_ATTRS = {"brdfibl:cubeLayout": "strip", "brdfibl:faceOrder": "+X -X +Y -Y +Z -Z"}


def sphere_normals(w, h):
    """Object mask and normals of the default ortho camera, from the conventions."""
    x = ((np.arange(w) + 0.5) / w * 2 - 1) * 1.1 * w / h
    y = -((np.arange(h) + 0.5) / h * 2 - 1) * 1.1
    xx, yy = np.meshgrid(x, y)
    mask = xx * xx + yy * yy < 1
    n = np.stack([xx, yy, np.sqrt(np.maximum(0, 1 - xx * xx - yy * yy))], axis=-1)
    return mask, n


def rel_mse(x, ref, mask):
    d = x[mask][:, :3].astype(np.float64) - ref[mask][:, :3]
    return float(np.mean(d * d / (ref[mask][:, :3].astype(np.float64) ** 2 + 0.01)))


def write_cube(path, faces):
    write_exr(path, np.concatenate(list(faces), axis=1), CUBE_ATTRS)


@pytest.fixture(scope="module")
def hdri_cube(tmp_path_factory):
    """A real HDRI (Blender's courtyard, or the shipped studio map without blender-data) as a 16-face cube."""
    tmp = tmp_path_factory.mktemp("hdri")
    src = BLENDER_WORLDS / "courtyard.exr"
    cube = tmp / "hdri16.exr"
    if src.exists():
        run("latlong2cube", src, "-o", cube, "--face-size", "16", "--sanitize")
    else:
        run("latlong2cube", ENVMAPS / "studio.exr", "-o", cube, "--face-size", "16")
    return cube


@pytest.fixture(scope="module")
def cubes64(tmp_path_factory):
    """The sun map and a real HDRI as 64-face cubes."""
    tmp = tmp_path_factory.mktemp("c64")
    out = {}
    for name, src, extra in [("sky-sun", ENVMAPS / "sky-sun.exr", []),
                             ("courtyard", BLENDER_WORLDS / "courtyard.exr", ["--sanitize"])]:
        if src.exists():
            run("latlong2cube", src, "-o", tmp / f"{name}.exr", "--face-size", "64", *extra)
            out[name] = tmp / f"{name}.exr"
    return out


@pytest.fixture(scope="module")
def small_lights(tmp_path_factory):
    """A 64-face cube: a dim sky of 0.05 with 40 single-texel lights of 2000 (seeded)."""
    f = 64
    rng = np.random.default_rng(11)
    faces = np.full((6, f, f, 3), 0.05, np.float32)
    for _ in range(40):
        faces[rng.integers(6), rng.integers(f), rng.integers(f)] = 2000.0
    path = tmp_path_factory.mktemp("lights") / "lights.exr"
    write_cube(path, faces)
    return path


# ---- exactness ----

@pytest.mark.parametrize("definition", ["1", "3"])
def test_furnace_is_exact_with_lambert(tmp_path, definition):
    pixels, attrs = render(tmp_path, "f", "lambert.brdf", "--mode", "convolution", "--ibl", ENVMAPS / "furnace.exr",
                           "--resolution", "12", "--param", "albedo=0.25,0.25,0.25", "--background", "transparent",
                           "--convolution-definition", definition)
    mask, _ = sphere_normals(12, 12)
    assert np.array_equal(pixels[..., 3] > 0, mask)
    assert np.max(np.abs(pixels[mask][:, :3] - 0.25)) < 1e-5
    assert attrs["brdfibl:nanCount"] == "0" and attrs["brdfibl:convolutionDefinition"] == definition
    assert attrs["brdfibl:convolutionComplete"] == "1"


def numpy_lambert(faces, k, normals, albedo):
    """sum over k x k sub-cells of every texel: L (albedo / pi) max(N.w, 0) x exact sub-cell solid angle."""
    f = faces.shape[1]
    s = (np.arange(f * k) + 0.5) / (f * k) * 2 - 1
    a, b = np.meshgrid(s, s)
    weights = cube_solid_angles(f * k).reshape(-1)
    out = np.zeros(normals.shape[:-1] + (3,))
    for face in range(6):
        d = np.stack(face_direction(face, a, b), axis=-1)
        d = (d / np.linalg.norm(d, axis=-1, keepdims=True)).reshape(-1, 3)
        radiance = np.repeat(np.repeat(faces[face].astype(np.float64), k, axis=0), k, axis=1).reshape(-1, 3)
        cos = np.maximum(normals @ d.T, 0)  # (pixels, cells)
        out += (cos * weights) @ radiance
    return out * albedo / np.pi


@pytest.mark.parametrize("definition", [1, 3])
def test_lambert_under_a_real_hdri_matches_a_numpy_oracle(tmp_path, hdri_cube, definition):
    pixels, _ = render(tmp_path, "o", "lambert.brdf", "--mode", "convolution", "--ibl", hdri_cube, "--resolution", "16",
                       "--param", "albedo=0.5,0.5,0.5", "--convolution-definition", str(definition))
    faces = np.stack([read_exr(hdri_cube)[0][:, k * 16:(k + 1) * 16, :3] for k in range(6)])
    mask, n = sphere_normals(16, 16)
    expected = numpy_lambert(faces, definition, n[mask], 0.5)
    got = pixels[mask][:, :3]
    assert np.max(np.abs(got - expected) / np.maximum(1, expected)) < 1e-5, np.max(np.abs(got - expected))
    assert expected.max() > 0.05  # a real signal


# ---- aliasing and definition auto ----

def test_definition_auto_removes_near_mirror_aliasing(tmp_path, small_lights):
    common = ["--ibl", small_lights, "--resolution", "32", "--param", "alpha=0.01"]
    ref, _ = render(tmp_path, "mis", "ggx.brdf", *common, "--mode", "mis", "--samples", "16384")
    mask, _ = sphere_normals(32, 32)
    k1, _ = render(tmp_path, "k1", "ggx.brdf", *common, "--mode", "convolution", "--convolution-definition", "1")
    auto, attrs = render(tmp_path, "auto", "ggx.brdf", *common, "--mode", "convolution")
    e1, eauto = rel_mse(k1, ref, mask), rel_mse(auto, ref, mask)
    print(f"relMSE vs mis: K=1 {e1:.3g}, auto (K={attrs['brdfibl:convolutionDefinition']}) {eauto:.3g}")
    assert int(attrs["brdfibl:convolutionDefinition"]) > 1
    # Measured here: K=1 4.6e-3, auto (bands 0:3 45:8 75:24 85:58 88:1 89.5:1, near the lobe) 3.2e-4, K=9 everywhere
    # 3.6e-4 (the rest is the edges of the lights' texels and the mis noise).
    assert eauto < ALIASING_TOLERANCE
    assert e1 > 2e-3 and e1 > 5 * eauto


# docs/brdf-render.md: definition auto's stated error on a near-mirror under single-texel lights.
ALIASING_TOLERANCE = 1e-3


def test_definition_auto_keeps_lambert_at_one(tmp_path, small_lights):
    _, attrs = render(tmp_path, "l", "lambert.brdf", "--ibl", small_lights, "--resolution", "4", "--mode",
                      "convolution")
    assert attrs["brdfibl:convolutionDefinition"] == "1"
    assert abs(float(attrs["brdfibl:lobeWidth"]) - math.sqrt(1.5 * math.pi)) < 0.01  # lambert: 3 pi / 2 sr


def test_definition_auto_resolves_a_grazing_plane(tmp_path):
    # The plane at 85 degrees, GGX alpha 0.1, 32-face sun map: the horizon squeezes the lobe to a
    # sliver (narrow width 0.07 at the probe's 85-degree view, 0.26 by area at 75), so a
    # definition from the 0-75 degree views alone (K = 1) gave half the light (measured here:
    # K = 1 0.0381, auto 0.0587, K = 16 0.0592, mis 0.0592). Auto must be within 2% of K = 16.
    cube = tmp_path / "sun32.exr"
    run("latlong2cube", ENVMAPS / "sky-sun.exr", "-o", cube, "--face-size", "32")
    common = ["--ibl", cube, "--mesh", "plane", "--mesh-tilt", "85", "--resolution", "16x64", "--param",
              "alpha=0.1", "--background", "transparent", "--mode", "convolution"]
    means = {}
    for k in ("1", "16", "auto"):
        img, attrs = render(tmp_path, f"k{k}", "ggx.brdf", *common, "--convolution-definition", k)
        mask = img[..., 3] > 0
        assert mask.sum() > 16
        means[k] = float(img[mask][:, :3].mean())
        if k == "auto":
            bands = dict(b.split(":") for b in attrs["brdfibl:convolutionDefinitionByView"].split())
    print(means, bands)
    assert bands["0"] == "1" and int(bands["85"]) > 1
    assert abs(means["auto"] / means["16"] - 1) < 0.02
    assert abs(means["1"] / means["16"] - 1) > 0.2


@pytest.fixture(scope="module")
def sparse_lights(tmp_path_factory):
    """A 16-face cube: zero but for 1 texel in 8 of random radiance up to 50 (seeded); zero texels
    are skipped, so even a near-delta lobe's full definition stays cheap."""
    f = 16
    rng = np.random.default_rng(5)
    faces = np.zeros((6, f, f, 3), np.float32)
    lit = rng.random((6, f, f)) < 0.125
    faces[lit] = rng.random((int(lit.sum()), 3)).astype(np.float32) * 50
    path = tmp_path_factory.mktemp("sparse") / "sparse.exr"
    write_cube(path, faces)
    return path


@pytest.mark.parametrize("alpha,res", [("0.01", 16), ("0.001", 6)])
def test_sub_cells_only_near_the_lobe_match_the_full_definition(tmp_path, sparse_lights, alpha, res):
    # Definition auto subdivides only texels within the lobe radius of a pixel's mirror direction
    # (all but 1e-3 of the lobe inside it). Against K x K on every texel, on the pixels of the
    # first view band (N.V > cos 45 degrees, where auto's K is that band's), the stated
    # tolerance: relMSE 1e-6 (measured here: 0.01 7.6e-10, 0.001 7.0e-9; K = 1 0.33 and 0.16; with the radius
    # cut to a tenth, 2.1e-4 and 5.6e-6).
    common = ["--ibl", sparse_lights, "--resolution", str(res), "--param", f"alpha={alpha}", "--mode",
              "convolution"]
    auto, attrs = render(tmp_path, "auto", "ggx.brdf", *common)
    radius = float(attrs["brdfibl:convolutionLobeRadius"])
    assert radius < 0.6  # gathered about the mirror direction: most texels are not subdivided
    k = attrs["brdfibl:convolutionDefinitionByView"].split()[0].split(":")[1]
    assert int(k) > 4
    # An explicit K past the documented limit of 64 (core/limits.hpp) needs --allow-huge.
    full, _ = render(tmp_path, "full", "ggx.brdf", *common, "--convolution-definition", k, "--allow-huge")
    one, _ = render(tmp_path, "one", "ggx.brdf", *common, "--convolution-definition", "1")
    mask, n = sphere_normals(res, res)
    mask &= n[..., 2] > math.cos(math.radians(45))
    assert mask.sum() >= 4
    e, e1 = rel_mse(auto, full, mask), rel_mse(one, full, mask)
    print(f"alpha {alpha}: K {k}, radius {radius:.3g}, relMSE auto {e:.3g}, K=1 {e1:.3g}")
    assert e < LOBE_TOLERANCE
    assert e1 > 100 * LOBE_TOLERANCE


# docs/brdf-render.md: the stated error of sub-cells only near the lobe against K x K everywhere.
LOBE_TOLERANCE = 1e-6


def test_definition_auto_resolves_a_view_near_89_degrees(tmp_path):
    # The plane at 88.5 degrees, GGX alpha 0.05, 32-face sun map: the lobe keeps narrowing past
    # 85 degrees (narrow width at the probe's 85, 88 and 89.5-degree views), so the 85-degree
    # view's K alone (the 75-85 band's, 9) gave 0.0847 against mis 0.0954 (11% low). Measured
    # here: auto (88-89.5 band K = 17) 0.0934, K = 24 0.0949, K = 64 0.0954, mis 0.0954: within
    # GRAZING_TOLERANCE.
    cube = tmp_path / "sun32.exr"
    run("latlong2cube", ENVMAPS / "sky-sun.exr", "-o", cube, "--face-size", "32")
    common = ["--ibl", cube, "--mesh", "plane", "--mesh-tilt", "88.5", "--resolution", "16x64", "--param",
              "alpha=0.05", "--background", "transparent"]
    means = {}
    for name, extra in [("mis", ["--mode", "mis", "--samples", "4096"]), ("auto", ["--mode", "convolution"])]:
        img, attrs = render(tmp_path, name, "ggx.brdf", *common, *extra)
        mask = img[..., 3] > 0
        assert mask.sum() > 16
        means[name] = float(img[mask][:, :3].mean())
        if name == "auto":
            bands = dict(b.split(":") for b in attrs["brdfibl:convolutionDefinitionByView"].split())
    img, _ = render(tmp_path, "k85", "ggx.brdf", *common, "--mode", "convolution", "--convolution-definition",
                    bands["75"], "--allow-huge")
    means["85 only"] = float(img[img[..., 3] > 0][:, :3].mean())
    print(means, bands)
    assert int(bands["88"]) > int(bands["75"]) > 1
    assert abs(means["auto"] / means["mis"] - 1) < GRAZING_TOLERANCE
    assert abs(means["85 only"] / means["mis"] - 1) > 2 * GRAZING_TOLERANCE


# docs/convolution.md: definition auto's stated error on the mean of a plane seen at any view angle.
GRAZING_TOLERANCE = 0.03


@pytest.mark.parametrize("tilt,rows", [("89", "1024"), ("89.9", "4096")])
def test_definition_auto_keeps_the_grazing_bound_up_to_the_horizon(tmp_path, tilt, rows):
    # GGX alpha 0.3 on a 32-face sun map: its narrow width (0.25 rad at 89.5 degrees) gave K = 1
    # in every band, and the horizon's kink left auto 4.1% low at 89 degrees and 5.4% at 89.9
    # against K = 16 (the last band took the 89.5-degree view's K; the 89.99-degree horizon
    # view and the horizon's rule now give 88:2 89.5:3: 1.0% and 0.7%).
    cube = tmp_path / "sun32.exr"
    run("latlong2cube", ENVMAPS / "sky-sun.exr", "-o", cube, "--face-size", "32")
    common = ["--ibl", cube, "--mesh", "plane", "--mesh-tilt", tilt, "--resolution", f"16x{rows}", "--param",
              "alpha=0.3", "--background", "transparent", "--mode", "convolution"]
    auto, attrs = render(tmp_path, "auto", "ggx.brdf", *common)
    ref, _ = render(tmp_path, "k16", "ggx.brdf", *common, "--convolution-definition", "16")
    mask = ref[..., 3] > 0
    assert mask.sum() >= 64
    ratio = float(auto[mask][:, :3].mean() / ref[mask][:, :3].mean())
    print(tilt, ratio, attrs["brdfibl:convolutionDefinitionByView"])
    assert abs(ratio - 1) < GRAZING_TOLERANCE


def test_anisotropic_lobes_are_probed_along_both_tangent_axes(tmp_path, sparse_lights):
    # ward_xy 0.01 x 0.3 and its axes swapped: a probe at one azimuth (toward +X) measured the
    # first by its wide axis at grazing views (bands 45:12 75:6 85:6 88:5 against 18 18 23 42 for
    # the swapped lobe); probed along both axes they get the same definition.
    common = ["--ibl", sparse_lights, "--resolution", "12", "--mode", "convolution"]
    bands = {}
    for ax, ay in [("0.01", "0.3"), ("0.3", "0.01")]:
        img, attrs = render(tmp_path, f"w{ax}", "ward_xy.brdf", *common, "--param", f"alpha_x={ax}", "--param",
                            f"alpha_y={ay}")
        bands[ax] = attrs["brdfibl:convolutionDefinitionByView"]
        if ax == "0.01":
            auto = img
    print(bands)
    assert bands["0.01"] == bands["0.3"]
    # The near-mirror axis resolved: auto against twice its largest K on every texel.
    k = max(int(b.split(":")[1]) for b in bands["0.01"].split())
    full, _ = render(tmp_path, "wfull", "ward_xy.brdf", *common, "--param", "alpha_x=0.01", "--param",
                     "alpha_y=0.3", "--convolution-definition", str(2 * k), "--allow-huge")
    mask, _ = sphere_normals(12, 12)
    e = rel_mse(auto, full, mask)
    print("relMSE auto vs K", 2 * k, e)
    assert e < ANISOTROPIC_TOLERANCE


ANISOTROPIC_TOLERANCE = 1e-3


# ---- order ----

def texels_to_reach(log, texels_per_row, target):
    rows = [r.split(",") for r in log.read_text().splitlines()[1:]]
    for r in rows:
        if float(r[4]) <= target:
            return int(r[1])
    return None


def test_luminance_order_converges_in_fewer_texels_than_linear(tmp_path, cubes64):
    cube = cubes64["sky-sun"]
    # GGX alpha 0.3 (measured here: luminance 14944 texels, linear 22416 of 24576). Under lambert the
    # luminance order loses on relMSE (21841 vs 19734): the dim pixels facing the ground weigh most
    # in relMSE and their texels come last (docs/brdf-render.md).
    common = ["--ibl", cube, "--resolution", "24", "--mode", "convolution", "--convolution-definition", "1",
              "--param", "alpha=0.3"]
    render(tmp_path, "final", "ggx.brdf", *common)
    reached = {}
    for order in ["linear", "luminance"]:
        log = tmp_path / f"{order}.csv"
        final, attrs = render(tmp_path, order, "ggx.brdf", *common, "--convolution-order", order, "--passes", "64",
                              "--reference", tmp_path / "final.exr", "--error-log", log)
        rows = [r.split(",") for r in log.read_text().splitlines()[1:]]
        relmse = [float(r[4]) for r in rows]
        # Partial sums of non-negative terms: the error never grows, and ends at float summation error.
        assert all(b <= a * (1 + 1e-6) + 1e-12 for a, b in zip(relmse, relmse[1:])), relmse
        assert relmse[-1] < 1e-10 and len(rows) == 64
        assert int(rows[-1][1]) == int(attrs["brdfibl:texelsVisited"])
        reached[order] = texels_to_reach(log, None, 1e-3)
    print("texels to relMSE 1e-3:", reached)
    assert reached["luminance"] < reached["linear"]


# ---- levels ----

LEVEL_CASES = [("lambert.brdf", []), ("ggx.brdf", ["--param", "alpha=0.3"]), ("ggx.brdf", ["--param", "alpha=0.5"]),
               ("ggx.brdf", ["--param", "alpha=0.15"])]


@pytest.mark.parametrize("env", ["courtyard", "sky-sun"])
def test_level_auto_coarsens_a_rough_brdf_within_tolerance(tmp_path, cubes64, env):
    # What the probe guarantees (docs/brdf-render.md, --level auto): the chosen level's relMSE
    # against level 0 on the probe's 16-pixel render is <= tolerance / 2; the full image's is
    # checked here, with the level-0 and chosen-level images at 48^2, under a real HDRI and under
    # the sun map (one texel-sized bright source: the hard case for a coarser level).
    if env not in cubes64:
        pytest.skip("blender-data not installed")
    cube = cubes64[env]
    common = ["--ibl", cube, "--resolution", "48", "--mode", "convolution"]
    tol = 1e-4 if env == "courtyard" else 1e-3  # the sun's level 1 is at ~2e-4
    mask, _ = sphere_normals(48, 48)
    for brdf, params in LEVEL_CASES:
        fine, fa = render(tmp_path, "fine", brdf, *common, *params, "--level", "0")
        coarse, ca = render(tmp_path, "coarse", brdf, *common, *params, "--level", "auto", "--level-tolerance",
                            str(tol))
        level = ca["brdfibl:convolutionLevel"]
        e = rel_mse(coarse, fine, mask)
        probe = dict(p.split(":") for p in ca["brdfibl:levelProbe"].split())
        print(env, brdf, params, "level", level, ca.get("brdfibl:convolutionCut"), ca["brdfibl:levelProbe"],
              "relMSE", e, "full/probe", e / float(probe[level]) if level != "0" else None)
        assert e <= tol
        assert float(level) >= 1, ca["brdfibl:levelProbe"]
        assert float(probe[level]) <= tol / 4
        assert int(ca["brdfibl:texelsVisited"]) < int(fa["brdfibl:texelsVisited"]) / 3


@pytest.mark.parametrize("scene", [["--camera", "persp"], ["--mesh", "plane", "--mesh-tilt", "60"],
                                   ["--theta", "40", "--phi", "70"]])
def test_level_auto_cut_stays_within_tolerance_off_the_ortho_sphere(tmp_path, cubes64, scene):
    # The cut's weight maps each direction to the view that reflects toward it with V = +Z
    # (persp: within the camera's angular radius); a perspective camera, a tilted plane and a
    # rotated map must stay within the tolerance too, at a cut coarser than level 0.
    if "courtyard" not in cubes64:
        pytest.skip("blender-data not installed")
    common = ["--ibl", cubes64["courtyard"], "--resolution", "48", "--mode", "convolution", "--background",
              "transparent", *scene]
    for brdf, params in LEVEL_CASES[:2]:
        fine, fa = render(tmp_path, "fine", brdf, *common, *params, "--level", "0")
        coarse, ca = render(tmp_path, "coarse", brdf, *common, *params, "--level", "auto", "--level-tolerance", "1e-4")
        e = rel_mse(coarse, fine, fine[..., 3] > 0)
        print(scene, brdf, ca["brdfibl:convolutionLevel"], ca["brdfibl:levelProbe"], "relMSE", e)
        assert float(ca["brdfibl:convolutionLevel"]) >= 2 and e <= 1e-4
        assert int(ca["brdfibl:texelsVisited"]) < int(fa["brdfibl:texelsVisited"]) / 10


@pytest.mark.parametrize("env", ["courtyard", "sky-sun"])
def test_level_auto_keeps_a_near_mirror_at_the_finest(tmp_path, cubes64, env):
    if env not in cubes64:
        pytest.skip("blender-data not installed")
    _, attrs = render(tmp_path, "m", "ggx.brdf", "--ibl", cubes64[env], "--resolution", "8", "--mode",
                      "convolution", "--param", "alpha=0.01", "--level", "auto")
    assert attrs["brdfibl:convolutionLevel"] == "0", attrs["brdfibl:levelProbe"]


@pytest.mark.parametrize("scene", [[], ["--camera", "persp"], ["--mesh", "plane", "--mesh-tilt", "60"]])
def test_level_probe_split_over_threads_sums_the_same(tmp_path, hdri_cube, monkeypatch, scene):
    # On llvmpipe each level probe's sum is split in one part per thread, drawn a tile apart and
    # added up on the CPU; one thread and three must probe the same relMSE at every level (a part
    # drawn with the wrong pixel origin would miss the object and leave its texels out).
    args = ["--ibl", hdri_cube, "--resolution", "24", "--mode", "convolution", "--level", "auto",
            "--level-tolerance", "1", *scene]
    probes = {}
    for threads in ["1", "3"]:
        monkeypatch.setenv("LP_NUM_THREADS", threads)
        _, attrs = render(tmp_path, f"t{threads}", "lambert.brdf", *args)
        probes[threads] = dict(p.split(":") for p in attrs["brdfibl:levelProbe"].split())
    assert len(probes["1"]) >= 2 and probes["1"].keys() == probes["3"].keys(), probes
    for level, e in probes["1"].items():
        assert float(e) > 0
        assert float(probes["3"][level]) == pytest.approx(float(e), rel=1e-2), (level, probes)


def test_verbose_prints_the_planning_steps(tmp_path, hdri_cube):
    # --verbose: one line per planning step, the level probes those of brdfibl:levelProbe (and level 0),
    # the final list's texel count the metadata's; without it (and --quiet) nothing on stderr.
    import re
    out = tmp_path / "v.exr"
    args = [BRDFS / "lambert.brdf", "--ibl", hdri_cube, "--resolution", "8", "--mode", "convolution", "--level",
            "auto", "--level-tolerance", "1e-4", "--export", out]
    proc = run("brdf-render", *args, "--quiet", "--verbose")
    _, attrs = read_exr(out)
    steps = re.findall(r"^brdf-render: +[0-9.]+ s  convolution: (.*)  \(cpu [0-9.]+ s\)$", proc.stderr, re.M)
    assert "lobe probe" in steps, proc.stderr
    probed = [m.group(1) for m in map(re.compile(r"level probe ([0-9.]+) \(\d+ texels\)").fullmatch, steps) if m]
    assert probed == ["0"] + [p.split(":")[0] for p in attrs["brdfibl:levelProbe"].split()], proc.stderr
    listed = [m for m in map(re.compile(r"texel list \((\d+) texels, luminance order\)").fullmatch, steps) if m]
    assert [int(m.group(1)) for m in listed] == [int(attrs["brdfibl:convolutionTexels"])], proc.stderr
    assert run("brdf-render", *args, "--quiet").stderr == ""


def test_level_probe_grows_with_a_narrower_lobe(tmp_path, cubes64):
    # The probe's pixels must sample a narrow lobe's error: ceil(2.4 x 4 x 1.1 / width) pixels a
    # side, 8 at least (GGX 0.3's 0.67 rad gives 16, 0.15's 0.35 rad 30), and past 64 none.
    import math
    import re
    if "courtyard" not in cubes64:
        pytest.skip("blender-data not installed")
    sizes = {}
    for alpha in ["0.6", "0.3", "0.15", "0.02"]:
        out = tmp_path / f"a{alpha}.exr"
        proc = run("brdf-render", BRDFS / "ggx.brdf", "--param", f"alpha={alpha}", "--ibl", cubes64["courtyard"],
                   "--resolution", "128", "--mode", "convolution", "--level", "auto", "--level-tolerance", "1e-4",
                   "--passes", "1", "--export", out, "--quiet", "--verbose")
        _, attrs = read_exr(out)
        m = re.search(r"lobe widths \(region level (\d+), probe (\d+)\)", proc.stderr)
        assert m, proc.stderr
        sizes[alpha] = int(m.group(2))
        width = float(attrs["brdfibl:lobeWidth"])  # K = 1 lobes: the same coarse measurement the size came from
        if alpha != "0.02":
            assert sizes[alpha] == max(8, math.ceil(2.4 * 4 * 1.1 / width - 1e-9)), (alpha, width, proc.stderr)
        probed = re.findall(r"level probe 0 \(", proc.stderr)
        assert len(probed) == (1 if sizes[alpha] <= 64 and int(m.group(1)) > 0 else 0), proc.stderr
    assert sizes["0.6"] < 16 and sizes["0.3"] == 16 and sizes["0.15"] > 16 and sizes["0.02"] > 64, sizes


def test_explicit_level_preserves_power(tmp_path, hdri_cube):
    # Lambert's lobe is smooth: level 2 (face 4) changes the image little, and a furnace stays a furnace.
    fine, _ = render(tmp_path, "l0", "lambert.brdf", "--mode", "convolution", "--ibl", hdri_cube, "--resolution", "8")
    coarse, attrs = render(tmp_path, "l2", "lambert.brdf", "--mode", "convolution", "--ibl", hdri_cube,
                           "--resolution", "8", "--level", "2")
    assert attrs["brdfibl:convolutionFaceSize"] == "4"
    mask, _ = sphere_normals(8, 8)
    assert 0 < rel_mse(coarse, fine, mask) < 1e-2
    f, _ = render(tmp_path, "fz", "lambert.brdf", "--mode", "convolution", "--ibl", ENVMAPS / "furnace.exr",
                  "--resolution", "8", "--level", "3", "--background", "transparent")
    # Lambert's default albedo 0.8 at every level; level 3 (face 21) texels are ~0.1 rad wide, and one
    # centre per texel integrates the cosine to ~1e-4 there.
    assert attrs["brdfibl:convolutionFaceSize"] == "4"
    assert np.max(np.abs(f[mask][:, :3] - 0.8)) < 1e-3


def numpy_level_lambert(faces, level, normals, albedo):
    """Level `level` as the docs state it, independently: each texel the solid-angle-weighted mean of its
    2^level x 2^level level-0 texels, evaluated at the power centroid of their centres (luminance x solid
    angle), with its own solid angle: sum of L (albedo / pi) max(N.d, 0) x solid angle."""
    f, m = faces.shape[1], 2 ** level
    omega, dirs = cube_solid_angles(f), cube_directions(f)
    lum = faces.astype(np.float64) @ np.array([0.2126, 0.7152, 0.0722])
    out = np.zeros(normals.shape[:-1] + (3,))
    for face in range(6):
        blocks = lambda x: x.reshape(f // m, m, f // m, m, *x.shape[2:]).sum(axis=(1, 3))
        power = blocks(faces[face].astype(np.float64) * omega[..., None]).reshape(-1, 3)
        centroid = blocks((lum[face] * omega)[..., None] * dirs[face]).reshape(-1, 3)
        d = centroid / np.linalg.norm(centroid, axis=-1, keepdims=True)
        out += np.maximum(normals @ d.T, 0) @ power
    return out * albedo / np.pi


def test_coarse_levels_evaluate_texels_at_their_power_centroid(tmp_path):
    # A dim sky and one bright texel in the corner of its 4 x 4 block: --level 2 evaluates the block at
    # the light's side (its power centroid), matching the oracle; at the block's centre
    # the image would be off by ~1e-2 relative, and the level-0 image stays close.
    f = 16
    faces = np.full((6, f, f, 3), 0.02, np.float32)
    faces[4, 5, 9] = 500.0  # +Z, block (1, 2) of level 2, off its centre
    faces[0, 12, 3] = [50.0, 20.0, 5.0]
    cube = tmp_path / "light.exr"
    write_cube(cube, faces)
    common = ["--mode", "convolution", "--ibl", cube, "--resolution", "16", "--param", "albedo=0.5,0.5,0.5"]
    coarse, attrs = render(tmp_path, "l2", "lambert.brdf", *common, "--level", "2")
    fine, _ = render(tmp_path, "l0", "lambert.brdf", *common, "--level", "0")
    assert attrs["brdfibl:convolutionFaceSize"] == "4"
    mask, n = sphere_normals(16, 16)
    expected = numpy_level_lambert(faces, 2, n[mask], 0.5)
    got = coarse[mask][:, :3]
    assert np.max(np.abs(got - expected) / np.maximum(1e-3, expected)) < 1e-4
    # The same level evaluated at its texels' centres: level 2's radiance as a 4-face cube, one centre each.
    omega = cube_solid_angles(f)[..., None]
    level2 = np.stack([(faces[k] * omega).reshape(4, 4, 4, 4, 3).sum(axis=(1, 3)) /
                       omega.reshape(4, 4, 4, 4, 1).sum(axis=(1, 3)) for k in range(6)])
    centred = numpy_lambert(level2, 1, n[mask], 0.5)
    level0 = fine[mask][:, :3].astype(np.float64)
    err = lambda x: float(np.mean((x - level0) ** 2 / (level0 ** 2 + 0.01)))
    print("relMSE against level 0: centroid", err(got), "centre", err(centred))
    assert err(got) < err(centred) / 10


# ---- passes ----

def test_any_pass_count_gives_the_same_image(tmp_path, hdri_cube):
    common = ["--mode", "convolution", "--ibl", hdri_cube, "--resolution", "16", "--param", "alpha=0.2"]
    base, attrs = render(tmp_path, "p1", "ggx.brdf", *common, "--passes", "1")
    mask, _ = sphere_normals(16, 16)
    for extra in (["--passes", "7"], ["--passes", "5000"], ["--passes", "auto", "--max-draw-ms", "0.01"],
                  ["--convolution-order", "linear"]):
        x, a = render(tmp_path, "px", "ggx.brdf", *common, *extra)
        # Float summation of n non-negative terms in another grouping: |difference| <= 2 n 2^-24 of the sum.
        n = int(attrs["brdfibl:texelsVisited"])
        diff = np.max(np.abs(x[mask][:, :3] - base[mask][:, :3]) / np.maximum(base[mask][:, :3], 1e-6))
        assert 0 <= diff < 2 * n * 2.0 ** -24, (extra, diff)
        assert a["brdfibl:texelsVisited"] == attrs["brdfibl:texelsVisited"]
        if extra[:2] == ["--passes", "5000"]:
            assert a["brdfibl:passes"] == "5000"  # more passes than texels: some add nothing, all are valid


def test_sub_cell_draws_stay_under_the_loop_limit(tmp_path, cubes64):
    # Linear order keeps a draw's texels together, so most are above a pixel's horizon and run
    # all K x K sub-cells: draws sized by the loop limit must give the image of tiny draws.
    common = ["--mode", "convolution", "--ibl", cubes64["sky-sun"], "--resolution", "12", "--param", "alpha=0.2",
              "--convolution-definition", "2", "--convolution-order", "linear"]
    big, attrs = render(tmp_path, "big", "ggx.brdf", *common, "--passes", "1")
    small, _ = render(tmp_path, "small", "ggx.brdf", *common, "--passes", "2000")
    mask, _ = sphere_normals(12, 12)
    n = int(attrs["brdfibl:texelsVisited"])
    diff = np.max(np.abs(big[mask][:, :3] - small[mask][:, :3]) / np.maximum(small[mask][:, :3], 1e-6))
    assert diff < 2 * n * 2.0 ** -24, diff


def test_narrow_lobe_draws_stay_under_the_loop_limit(tmp_path, cubes64):
    # Phong 1e5 under the sun: only the texels near each pixel's mirror direction get K x K
    # sub-cells, and neighbouring pixels (one llvmpipe invocation, one loop counter) subdivide
    # different texels. Draws sized for one pixel alone were cut short by the driver (a pixel's
    # lobe lost: relMSE 0.02 against tiny draws at 8^2); sized for the invocation's lanes they
    # give the image of tiny draws.
    common = ["--mode", "convolution", "--ibl", cubes64["sky-sun"], "--resolution", "8", "--param", "n=100000",
              "--convolution-definition", "auto"]
    big, attrs = render(tmp_path, "big", "phong.brdf", *common, "--passes", "1")
    small, _ = render(tmp_path, "small", "phong.brdf", *common, "--passes", "2000")
    assert int(attrs["brdfibl:convolutionDefinition"]) > 1  # the sub-cells are what this tests
    mask, _ = sphere_normals(8, 8)
    n = int(attrs["brdfibl:texelsVisited"])
    diff = np.max(np.abs(big[mask][:, :3] - small[mask][:, :3]) / np.maximum(small[mask][:, :3], 1e-6))
    assert diff < 2 * n * 2.0 ** -24, diff


def test_draw_time_target_splits_into_timed_passes(tmp_path):
    _, attrs = render(tmp_path, "t", "lambert.brdf", "--mode", "convolution", "--resolution", "16",
                      "--max-draw-ms", "0.5", "--stats", tmp_path / "s.json")
    import json
    stats = json.loads((tmp_path / "s.json").read_text())[0]
    # One timed probe draw, then draws sized to 0.5 ms: many passes, one draw each.
    assert stats["passes"] == stats["draws"] > 2
    assert stats["texels_visited"] == stats["convolution_texels"] == int(attrs["brdfibl:texelsVisited"])
    assert int(attrs["brdfibl:texelsPerDraw"]) < stats["texels_visited"]


def test_zero_and_horizon_texels_are_skipped(tmp_path):
    # Only the -Z face lit: at 8x8 the ortho sphere's pixel-centre normals lean at most 76.5 degrees
    # from +Z, so the -Z face's texels within ~12 degrees of -Z are below every horizon; black faces are
    # never visited.
    f = 32
    faces = np.zeros((6, f, f, 3), np.float32)
    faces[5] = 1.0
    cube = tmp_path / "back.exr"
    write_cube(cube, faces)
    x, attrs = render(tmp_path, "b", "lambert.brdf", "--mode", "convolution", "--ibl", cube, "--resolution", "8")
    assert int(attrs["brdfibl:texelsSkippedZero"]) == 5 * f * f
    skipped = int(attrs["brdfibl:texelsSkippedHorizon"])
    assert 0 < skipped < f * f
    assert int(attrs["brdfibl:texelsVisited"]) == f * f - skipped
    # The NumPy oracle over every texel of -Z, skipped ones included, agrees: they contributed nothing.
    mask, n = sphere_normals(8, 8)
    assert np.max(np.abs(x[mask][:, :3] - numpy_lambert(faces, 1, n[mask], 0.8))) < 1e-6  # default albedo


def test_black_map_gives_a_black_object(tmp_path):
    cube = tmp_path / "black.exr"
    write_cube(cube, np.zeros((6, 4, 4, 3), np.float32))
    x, attrs = render(tmp_path, "k", "lambert.brdf", "--mode", "convolution", "--ibl", cube, "--resolution", "8")
    mask, _ = sphere_normals(8, 8)
    assert np.array_equal(x[..., 3] > 0, np.ones_like(mask)) and np.all(x[mask][:, :3] == 0)
    assert attrs["brdfibl:texelsVisited"] == "0" and attrs["brdfibl:texelsSkippedZero"] == "96"


# ---- bad input ----

def test_bad_convolution_options_are_one_line_and_no_output(tmp_path):
    out = tmp_path / "bad"
    cases = [
        ["--mode", "convolution", "--convolution-definition", "0"],
        ["--mode", "convolution", "--convolution-definition", "-2"],
        ["--mode", "convolution", "--convolution-definition", "fine"],
        ["--mode", "convolution", "--convolution-definition", "100000"],
        ["--mode", "convolution", "--level", "-1"],
        ["--mode", "convolution", "--level", "x"],
        ["--mode", "convolution", "--level", "40"],
        ["--mode", "convolution", "--level", "auto", "--level-tolerance", "0"],
        ["--mode", "convolution", "--convolution-order", "random"],
        ["--mode", "convolution", "--passes", "0"],
        ["--mode", "convolution", "--max-draw-ms", "0"],
        ["--mode", "mis", "--passes", "auto"],
        ["--mode", "mis", "--convolution-definition", "2"],
        ["--mode", "env-is", "--level", "auto"],
    ]
    for case in cases:
        proc = run("brdf-render", BRDFS / "lambert.brdf", *case, "--resolution", "4", "--export", out, "--quiet",
                   check=False)
        assert proc.returncode != 0, case
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("brdf-render: "), (case, proc.stderr)
        assert not list(tmp_path.glob("bad*")), case

"""mis's per-pixel allocation (--mis-env-fraction per-pixel) and optimal weights
(--mis-heuristic optimal, Kondapaneni et al. 2019) stay unbiased in every
combination, including pixels whose allocation goes to all-environment or all-BRDF,
and under a MIS-compensated table (issue 21; docs/mis.md). Each render is held
against the convolution at K = 8 by a z-test over the image and per pixel, with the
variance from the render's own variance image. Lambert under sky-sun at 16 faces:
pixels facing away from the sun want BRDF samples only, pixels facing it mostly
environment samples, so the probe gives both extremes at 32 pixels."""
import math

import numpy as np
import pytest

from conftest import SOURCE_DIR, read_exr, run, write_exr

BRDFS = SOURCE_DIR / "brdfs"
ENVMAPS = SOURCE_DIR / "envmaps"
RES = "32"


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """sky-sun at 16 faces, a plain and a compensated table, the lambert sphere's convolution."""
    d = tmp_path_factory.mktemp("alloc")
    cube = d / "sky16.exr"
    run("latlong2cube", ENVMAPS / "sky-sun.exr", "-o", cube, "--face-size", "16")
    run("envcdf", "build", cube, "-o", d / "plain.envcdf")
    run("envcdf", "build", cube, "-o", d / "comp.envcdf", "--mis-compensation")
    run("brdf-render", BRDFS / "lambert.brdf", "--ibl", cube, "--mode", "convolution", "--convolution-definition",
        "8", "--resolution", RES, "--background", "transparent", "--quiet", "--export", d / "ref")
    ref, _ = read_exr(d / "ref.exr")
    return d, cube, ref


def render_mis(tmp_path, scene, table, *args, name="x", variance=True):
    d, cube, _ = scene
    out = tmp_path / name
    proc = run("brdf-render", BRDFS / "lambert.brdf", "--ibl", cube, "--cdf", d / table, "--mode", "mis",
               "--resolution", RES, "--background", "transparent", *(["--variance"] if variance else []), "--quiet",
               "--export", out, *args, check=False)
    return proc, out


def z_scores(out, ref):
    x, attrs = read_exr(f"{out}.exr")
    var, _ = read_exr(f"{out}.variance.exr")
    mask = ref[..., 3] > 0
    err = x[mask][:, :3] - ref[mask][:, :3]
    v = var[mask][:, :3]
    total = err.sum() / math.sqrt(v.sum())
    per_pixel = err / np.sqrt(np.maximum(v, 1e-30))
    return total, per_pixel, attrs


@pytest.mark.parametrize("table,args", [
    ("plain.envcdf", ["--mis-env-fraction", "per-pixel"]),
    ("plain.envcdf", ["--mis-env-fraction", "per-pixel", "--mis-heuristic", "power"]),
    ("plain.envcdf", ["--mis-env-fraction", "per-pixel", "--mis-heuristic", "optimal"]),
    ("plain.envcdf", ["--mis-env-fraction", "0.5", "--mis-heuristic", "optimal"]),
    ("plain.envcdf", ["--mis-env-fraction", "auto", "--mis-heuristic", "optimal"]),
    ("plain.envcdf", ["--mis-env-fraction", "0.25", "--mis-heuristic", "optimal", "--mis-sampling", "one-sample"]),
    ("comp.envcdf", ["--mis-env-fraction", "per-pixel"]),
    ("comp.envcdf", ["--mis-env-fraction", "per-pixel", "--mis-heuristic", "optimal"]),
])
def test_every_allocation_and_heuristic_agrees_with_the_convolution(tmp_path, scene, table, args):
    # Eight independent renders of 16 passes (seeds apart). The image-wide test is a t-test over
    # the renders' summed errors: the sun makes each render's own variance estimate heavy-tailed
    # (summed z-scores from it spread 2.5 times wider than a unit normal over seeds), while eight
    # sums' spread estimates it honestly. |t| > 6 with 7 degrees of freedom has odds of 5e-4.
    _, _, ref = scene
    mask = ref[..., 3] > 0
    sums, images, variances = [], [], []
    for batch in range(8):
        proc, out = render_mis(tmp_path, scene, table, "--samples", "16", "--passes", "16", "--seed",
                               str(1100 + batch), *args, name=f"x{batch}")
        assert proc.returncode == 0, proc.stderr
        x, attrs = read_exr(f"{out}.exr")
        images.append(x)
        variances.append(read_exr(f"{out}.variance.exr")[0])
        sums.append(float((x[mask][:, :3] - ref[mask][:, :3]).sum()))
        assert np.isfinite(x).all()
    t = np.mean(sums) / (np.std(sums, ddof=1) / math.sqrt(len(sums)))
    assert abs(t) < 6, (t, sums)
    # Per pixel and channel, the mean image against the mean variance image / 8: a Gaussian tail
    # beyond 4 sigma is 6e-5; a biased pixel class shows as a cluster.
    err = np.mean(images, axis=0)[mask][:, :3] - ref[mask][:, :3]
    per_pixel = err / np.sqrt(np.maximum(np.mean(variances, axis=0)[mask][:, :3] / len(images), 1e-30))
    assert np.mean(np.abs(per_pixel) > 4) < 0.01, np.sort(np.abs(per_pixel).ravel())[-10:]
    out = tmp_path / "x0"
    attrs = read_exr(f"{out}.exr")[1]
    if "per-pixel" in args:
        alloc, _ = read_exr(f"{out}.mis-allocation.exr")
        share = alloc[..., 0][ref[..., 3] > 0]
        assert attrs["brdfibl:misAllocation"] == "per-pixel"
        assert share.min() == 0, "no pixel went to all-BRDF: the extremes are not tested"
        if table == "comp.envcdf":
            assert share.max() <= 15 / 16, "a compensated table needs a BRDF sample in every pass"
        else:
            assert share.max() == 1, "no pixel went to all-environment: the extremes are not tested"
    if "optimal" in args:
        assert int(attrs["brdfibl:misOptimalPixels"]) > 0, "the control variates were never used"


def test_optimal_weights_change_the_estimate(tmp_path, scene):
    # Same seed, same samples: balance and optimal differ only in the weights, so equal images
    # would mean the a_t never reached the shader.
    _, _, ref = scene
    images = []
    for heuristic in ("balance", "optimal"):
        proc, out = render_mis(tmp_path, scene, "plain.envcdf", "--samples", "16", "--passes", "4", "--seed", "3",
                               "--mis-heuristic", heuristic, name=heuristic)
        assert proc.returncode == 0, proc.stderr
        images.append(read_exr(f"{out}.exr")[0])
    mask = ref[..., 3] > 0
    assert np.mean(images[0][mask][:, :3] != images[1][mask][:, :3]) > 0.5


@pytest.mark.parametrize("args,words", [
    (["--mis-env-fraction", "per-pixel", "--mis-sampling", "one-sample"], "two-sample"),
    (["--mis-env-fraction", "per-pixel", "--sampler", "sobol"], "random"),
])
def test_per_pixel_refuses_what_it_cannot_split(tmp_path, scene, args, words):
    # Without --variance: sobol refuses that on its own.
    proc, out = render_mis(tmp_path, scene, "plain.envcdf", "--samples", "8", *args, name="bad", variance=False)
    assert proc.returncode == 64, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], proc.stderr
    assert not list(tmp_path.glob("bad*"))


@pytest.mark.parametrize("args,allocation", [
    (["--samples", "16", "--passes", "64"], "per-pixel"),  # 1024 spp: the full-size probe's 8 are 1/128
    (["--samples", "1024"], "per-pixel"),
    (["--samples", "16", "--passes", "63"], "fixed"),  # 1008 spp: F = 1/2
    (["--samples", "16", "--passes", "64", "--sampler", "sobol"], "fixed"),
    (["--samples", "16", "--passes", "64", "--mis-sampling", "one-sample"], "fixed"),
    (["--samples", "16", "--passes", "64", "--mis-env-fraction", "0.5"], "fixed"),
])
def test_the_default_allocation_follows_the_render(tmp_path, scene, args, allocation):
    # Without --mis-env-fraction, per-pixel where its probe serves and pays for itself (two-sample,
    # random, the probe's samples at most 1/128 of the render's: at 32 x 32 the probe is full size,
    # so 1024 spp), the fixed half-and-half split otherwise; each says so in its metadata, and
    # per-pixel's image is the explicit option's bit for bit.
    proc, out = render_mis(tmp_path, scene, "plain.envcdf", *args, "--seed", "5", name="d", variance=False)
    assert proc.returncode == 0, proc.stderr
    x, attrs = read_exr(f"{out}.exr")
    assert attrs["brdfibl:misAllocation"] == allocation, attrs["brdfibl:misAllocation"]
    if allocation == "fixed":
        assert float(attrs["brdfibl:misEnvFraction"]) == 0.5
        return
    proc, explicit = render_mis(tmp_path, scene, "plain.envcdf", *args, "--seed", "5", "--mis-env-fraction",
                                "per-pixel", name="e", variance=False)
    assert proc.returncode == 0, proc.stderr
    assert np.array_equal(x, read_exr(f"{explicit}.exr")[0])


@pytest.mark.parametrize("spp,allocation", [(64, "per-pixel"), (48, "fixed")])
def test_the_default_allocation_counts_the_probes_scale(tmp_path, scene, spp, allocation):
    # At 128 x 128 the probe is a quarter size (32 x 32 probe pixels of 8 samples): 1/128 of the
    # render's samples at 64 spp, so per-pixel from there and F = 1/2 below.
    d, cube, _ = scene
    out = tmp_path / "d"
    run("brdf-render", BRDFS / "lambert.brdf", "--ibl", cube, "--cdf", d / "plain.envcdf", "--mode", "mis",
        "--resolution", "128", "--samples", "16", "--passes", str(spp // 16), "--quiet", "--export", f"{out}.exr")
    assert read_exr(f"{out}.exr")[1]["brdfibl:misAllocation"] == allocation


def test_per_pixel_with_one_sample_per_pass_and_a_compensated_table_is_refused(tmp_path, scene):
    proc, out = render_mis(tmp_path, scene, "comp.envcdf", "--samples", "1", "--mis-env-fraction", "per-pixel",
                           name="bad")
    assert proc.returncode == 64 and "compensated" in proc.stderr, proc.stderr
    assert not list(tmp_path.glob("bad*"))


def test_studio_silhouette_gets_brdf_samples_and_centre_environment_samples(tmp_path):
    # GGX 0.05 under the studio map: at the centre the lobe is narrow against large soft lights
    # (environment sampling wins), at the silhouette the lobe stretches toward grazing and the
    # lights fall off (BRDF sampling wins). At 64 pixels the probe runs at half size (32).
    cube = tmp_path / "studio.exr"
    run("latlong2cube", ENVMAPS / "studio.exr", "-o", cube, "--face-size", "64")
    out = tmp_path / "s"
    run("brdf-render", BRDFS / "ggx.brdf", "--param", "alpha=0.05", "--ibl", cube, "--mode", "mis", "--resolution",
        "64", "--samples", "16", "--mis-env-fraction", "per-pixel", "--variance", "--background", "transparent",
        "--quiet", "--export", out)
    alloc, _ = read_exr(f"{out}.mis-allocation.exr")
    h, w = alloc.shape[:2]
    y, x = np.mgrid[0:h, 0:w]
    # The analytic sphere fills the image's height 2.2 with radius 1: r = distance from centre / radius.
    radius_px = h / 2.2
    r = np.hypot(x + 0.5 - w / 2, y + 0.5 - h / 2) / radius_px
    obj = alloc[..., 3] > 0
    share = alloc[..., 0]
    mean = share[obj].mean()
    silhouette = obj & (r > 0.9)
    centre = obj & (r < 0.5)
    assert silhouette.sum() > 20 and centre.sum() > 20
    assert share[silhouette].mean() < mean < share[centre].mean(), (share[silhouette].mean(), mean,
                                                                      share[centre].mean())


@pytest.mark.parametrize("args,words", [
    (["--mis-cost", "2"], "auto and per-pixel"),  # the fixed split has no model to weigh
    (["--mis-env-fraction", "per-pixel", "--mis-cost", "0"], "[0.01, 100]"),
    (["--mis-env-fraction", "per-pixel", "--mis-cost", "nan"], "[0.01, 100]"),
    (["--mis-env-fraction", "per-pixel", "--mis-cost", "brdf=2,envis=1"], "brdf=C[,env-is=E][,brdf-is=B]"),
    (["--mis-heuristic", "optimum"], "optimal"),
])
def test_cost_model_and_heuristic_options_are_checked(tmp_path, scene, args, words):
    proc, _ = render_mis(tmp_path, scene, "plain.envcdf", "--samples", "8", *args, name="bad")
    assert proc.returncode == 64, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], proc.stderr
    assert not list(tmp_path.glob("bad*"))


def test_the_cost_model_moves_the_split_and_is_recorded(tmp_path, scene):
    # A dearer BRDF sample can only move pixels toward environment samples.
    shares = []
    for cost in ("0.5", "20"):
        proc, out = render_mis(tmp_path, scene, "plain.envcdf", "--samples", "16", "--mis-env-fraction", "per-pixel",
                               "--mis-cost", cost, name=f"c{cost.replace('.', 'p')}")
        assert proc.returncode == 0, proc.stderr
        _, attrs = read_exr(f"{out}.exr")
        assert attrs["brdfibl:misCostModel"] == f"env=1 brdf={cost} env-is=1 brdf-is={cost} (--mis-cost)"
        shares.append(float(attrs["brdfibl:misEnvFraction"]))
    assert shares[0] < shares[1], shares
    # Without --mis-cost: the driver's stored model (llvmpipe's line, or the catch-all).
    proc, out = render_mis(tmp_path, scene, "plain.envcdf", "--samples", "16", "--mis-env-fraction", "per-pixel",
                           name="stored")
    assert proc.returncode == 0, proc.stderr
    assert "(calibration/mis-cost.txt: " in read_exr(f"{out}.exr")[1]["brdfibl:misCostModel"]


def test_an_all_brdf_allocation_renders_brdf_is_exactly(tmp_path, scene):
    # GGX 0.1 on a plane at 85 degrees under sky-sun: the probe gives every pixel BRDF samples
    # only; the passes then run brdf-is's program on the same random numbers, so the image is
    # brdf-is's bit for bit.
    d, cube, _ = scene
    common = [BRDFS / "ggx.brdf", "--param", "alpha=0.1", "--ibl", cube, "--mesh", "plane", "--mesh-tilt", "85",
              "--resolution", "64", "--samples", "16", "--passes", "2", "--seed", "4", "--quiet"]
    run("brdf-render", *common, "--mode", "brdf-is", "--export", tmp_path / "b.exr")
    run("brdf-render", *common, "--cdf", d / "plain.envcdf", "--mode", "mis", "--mis-env-fraction", "per-pixel",
        "--export", tmp_path / "m.exr")
    b, _ = read_exr(tmp_path / "b.exr")
    m, attrs = read_exr(tmp_path / "m.exr")
    assert "rendered by the brdf-is program" in attrs["brdfibl:misProbe"], attrs["brdfibl:misProbe"]
    assert float(attrs["brdfibl:misEnvFraction"]) == 0
    assert np.array_equal(b, m)


@pytest.mark.parametrize("res", ["64", "256"])
def test_each_pixel_renders_the_fixed_split_of_its_own_count(tmp_path, res):
    # GGX 0.3 under sky-sun at 64 pixels (the probe at 32: the passes read texel pixel / 2) and
    # 256 (the probe at 64: pixel / 4): a pixel the allocation gives n_env = k draws what the
    # fixed split F = k / 16 draws there, on the same random numbers, so the two images agree bit
    # for bit on those pixels. A lookup of another pixel's count would break it on the pixels
    # whose neighbours got other counts.
    cube = tmp_path / "sky.exr"
    run("latlong2cube", ENVMAPS / "sky-sun.exr", "-o", cube, "--face-size", "32")
    run("envcdf", "build", cube, "-o", tmp_path / "sky.envcdf")
    common = [BRDFS / "ggx.brdf", "--param", "alpha=0.3", "--ibl", cube, "--cdf", tmp_path / "sky.envcdf", "--mode",
              "mis", "--resolution", res, "--samples", "16", "--passes", "2", "--seed", "3", "--background",
              "transparent", "--quiet"]
    run("brdf-render", *common, "--mis-env-fraction", "per-pixel", "--variance", "--export", tmp_path / "p")
    p, attrs = read_exr(tmp_path / "p.exr")
    assert "rendered by" not in attrs["brdfibl:misProbe"], attrs["brdfibl:misProbe"]
    alloc, _ = read_exr(tmp_path / "p.mis-allocation.exr")
    counts = np.rint(alloc[..., 0] * 16).astype(int)
    obj = alloc[..., 3] > 0
    for k in (0, 4, 8, 12):
        at = obj & (counts == k)
        assert at.sum() >= 40, (k, at.sum(), attrs["brdfibl:misProbe"])
        run("brdf-render", *common, "--mis-env-fraction", str(k / 16), "--export", tmp_path / f"f{k}")
        f, _ = read_exr(tmp_path / f"f{k}.exr")
        assert np.array_equal(p[at], f[at]), (k, np.abs(p[at] - f[at]).max())
        # Elsewhere the counts differ, and so do the images: the comparison can fail.
        assert not np.array_equal(p[obj & ~at], f[obj & ~at]), k


def probe_variances(attrs):
    """auto's brdfibl:misProbe, "F:relVar ...", as {F: relVar}."""
    return {float(f): float(v) for f, v in (item.split(":") for item in attrs["brdfibl:misProbe"].split())}


def test_auto_probe_variances_survive_huge_near_equal_samples(tmp_path):
    # Lambert under a constant map: at the smallest probe fractions (1/16, 1/8) nearly every sample
    # is a BRDF sample of the same value, so their variance is a small difference of large squares.
    # At 1e19 plain squares overflow float (a sample ~1e19, 32 squares summed); taken about each
    # pixel's first samples, as the render's are, they give the same relative variances as at 100
    # (scale-free: the + 0.01 is negligible at both; 1e10 gives them to every digit, 1e19 within
    # 1.1%). The larger fractions' samples differ by their own size and overflow either way.
    variances = []
    for value in (100.0, 1e19):
        src, cube, cdf = (tmp_path / f"{value:g}.{ext}" for ext in ("src.exr", "cube.exr", "envcdf"))
        write_exr(src, np.full((32, 64, 3), value, np.float32))
        run("latlong2cube", src, "-o", cube, "--face-size", "16")
        run("envcdf", "build", cube, "-o", cdf)
        out = tmp_path / f"r{value:g}"
        run("brdf-render", BRDFS / "lambert.brdf", "--ibl", cube, "--cdf", cdf, "--mode", "mis",
            "--mis-env-fraction", "auto", "--resolution", "16", "--samples", "16", "--passes", "1", "--quiet",
            "--export", f"{out}.exr")
        variances.append(probe_variances(read_exr(f"{out}.exr")[1]))
    low, high = variances
    for f in (1 / 16, 1 / 8):
        assert math.isfinite(high[f]) and high[f] > 0, high
        assert high[f] == pytest.approx(low[f], rel=3e-2), (f, low[f], high[f])

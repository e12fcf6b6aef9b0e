"""brdf-render --sampler (docs/brdf-render.md, "Samplers"): the Owen-scrambled Sobol sampler
in every Monte Carlo mode. Would fail if a mode's estimate were biased under sobol, if passes
did not continue each pixel's sequence, if sobol did not converge faster than 1/N on a
smooth integrand, or if it brought NaN to the stiff cases. Small images: llvmpipe is slow."""
import numpy as np
import pytest
from statistics import NormalDist

from conftest import BLENDER_WORLDS, SOURCE_DIR, render, run, write_exr

BRDFS = SOURCE_DIR / "brdfs"
ENVMAPS = SOURCE_DIR / "envmaps"

MODES = {
    "uniform": ["--mode", "uniform"],
    "env-is": ["--mode", "env-is"],
    "brdf-is": ["--mode", "brdf-is"],
    "mis": ["--mode", "mis"],
    "mis-one-sample": ["--mode", "mis", "--mis-sampling", "one-sample"],
    "mis-auto": ["--mode", "mis", "--mis-env-fraction", "auto"],
}


def object_mask(pixels):
    return pixels[..., 3] > 0


def smooth_latlong(path, h=32):
    """Low-order spherical harmonics, everywhere positive: a smooth map."""
    v = (np.arange(h) + 0.5) / h
    u = (np.arange(2 * h) + 0.5) / (2 * h)
    theta, phi = np.meshgrid(np.pi * v, 2 * np.pi * u, indexing="ij")
    base = 1.0 + 0.5 * np.cos(theta) + 0.3 * np.sin(theta) * np.cos(phi) + 0.2 * np.sin(theta) ** 2 * np.sin(2 * phi)
    img = np.stack([base, 0.8 * base + 0.1 * np.cos(theta), 0.6 + 0.3 * np.sin(theta) * np.sin(phi)], axis=2)
    write_exr(path, img.astype(np.float32))


@pytest.fixture(scope="module")
def studio(tmp_path_factory):
    cube = tmp_path_factory.mktemp("studio") / "studio.exr"
    run("latlong2cube", ENVMAPS / "studio.exr", "-o", cube, "--face-size", "32")
    return cube


@pytest.fixture(scope="module")
def smooth(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("smooth")
    smooth_latlong(tmp / "smooth-ll.exr")
    run("latlong2cube", tmp / "smooth-ll.exr", "-o", tmp / "smooth.exr", "--face-size", "32")
    return tmp / "smooth.exr"


def t_critical(dof, alpha):
    """Two-sided Student-t quantile by the Cornish-Fisher expansion (Abramowitz-Stegun 26.7.5)."""
    z = NormalDist().inv_cdf(1 - alpha / 2)
    g1 = (z ** 3 + z) / 4
    g2 = (5 * z ** 5 + 16 * z ** 3 + 3 * z) / 96
    g3 = (3 * z ** 7 + 19 * z ** 5 + 17 * z ** 3 - 15 * z) / 384
    return z + g1 / dof + g2 / dof ** 2 + g3 / dof ** 3


def test_random_is_the_default_metadata_and_refusals(tmp_path, studio):
    common = ["--ibl", studio, "--resolution", "12", "--samples", "4", "--mode", "mis"]
    a, attrs = render(tmp_path, "a", "lambert.brdf", *common)
    b, _ = render(tmp_path, "b", "lambert.brdf", *common, "--sampler", "random")
    # --error-log's rows end with the sampler (any image of the size serves as its reference).
    s, sattrs = render(tmp_path, "s", "lambert.brdf", *common, "--sampler", "sobol", "--reference", tmp_path / "a.exr",
                       "--error-log", tmp_path / "s.csv")
    assert attrs["brdfibl:sampler"] == "random" and sattrs["brdfibl:sampler"] == "sobol"
    log = (tmp_path / "s.csv").read_text().splitlines()
    assert log[0].endswith(",sampler") and [row.split(",")[-1] for row in log[1:]] == ["sobol"], log
    assert a.tobytes() == b.tobytes() and a.tobytes() != s.tobytes()
    _, cattrs = render(tmp_path, "c", "lambert.brdf", "--ibl", studio, "--resolution", "8", "--mode", "convolution")
    assert "brdfibl:sampler" not in cattrs
    for args, what in [(["--sampler", "sobol", "--variance"], "--variance under --sampler sobol"),
                       (["--sampler", "halton"], "unknown sampler 'halton'"),
                       (["--sampler", "sobol", "--mode", "directional"], "--sampler is for the Monte Carlo modes")]:
        out = tmp_path / "bad"
        p = run("brdf-render", BRDFS / "lambert.brdf", "--ibl", studio, "--resolution", "8", "--export", out, *args,
                check=False)
        assert p.returncode == 64 and what in p.stderr and len(p.stderr.strip().splitlines()) == 1, p.stderr
        assert not (tmp_path / "bad.exr").exists()


@pytest.mark.parametrize("mode", [m for m in MODES if m != "mis-auto"])  # auto: F's rounding differs by N
def test_passes_continue_each_pixels_sequence(tmp_path, studio, mode):
    # Pass p, sample s is sequence index p x samples + s: 8 passes of 1 sample are one pass of
    # 8 bit for bit (the float sums add in the same order), and 4 passes of 4 one pass of 16
    # to float rounding. Two-sample mis sums its techniques in another order: to rounding only.
    # The random sampler keys by pass, so there the two differ by Monte Carlo noise.
    common = ["--ibl", studio, "--resolution", "12", "--background", "transparent", *MODES[mode], "--seed", "3"]
    ratios = {}
    for sampler in ["sobol", "random"]:
        one, _ = render(tmp_path, f"one-{sampler}", "ggx.brdf", *common, "--sampler", sampler, "--samples", "16")
        four, _ = render(tmp_path, f"four-{sampler}", "ggx.brdf", *common, "--sampler", sampler,
                         "--samples", "4", "--passes", "4")
        m = object_mask(one)
        ratios[sampler] = np.max(np.abs(one[m][:, :3] - four[m][:, :3]) / (np.abs(one[m][:, :3]) + 1e-3))
        if mode != "mis":
            a, _ = render(tmp_path, f"a-{sampler}", "ggx.brdf", *common, "--sampler", sampler, "--samples", "8")
            b, _ = render(tmp_path, f"b-{sampler}", "ggx.brdf", *common, "--sampler", sampler, "--samples", "1",
                          "--passes", "8")
            assert (a.tobytes() == b.tobytes()) == (sampler == "sobol"), sampler
    assert ratios["sobol"] < 1e-5 and ratios["random"] > 1e-2, ratios


@pytest.fixture(scope="module")
def courtyard(tmp_path_factory, smooth):
    """Blender's courtyard (a real HDRI, --sanitize) as a 32-face cube; the smooth map without blender-data."""
    src = BLENDER_WORLDS / "courtyard.exr"
    if not src.exists():
        return smooth
    cube = tmp_path_factory.mktemp("courtyard") / "courtyard.exr"
    run("latlong2cube", src, "-o", cube, "--face-size", "32", "--sanitize")
    return cube


# The modes whose estimate involves the BRDF's own sampling pdf (brdf-is, and mis's weights):
# GGX checks those; lambert checks every mode (uniform's and env-is's f L / p is unbiased
# for any f once p is right, and lambert's f is exact in the convolution).
BRDF_SAMPLED_MODES = ["brdf-is", "mis", "mis-one-sample", "mis-auto"]


@pytest.mark.parametrize("brdf,params,modes", [("lambert.brdf", [], list(MODES)),
                                               ("ggx.brdf", ["--param", "alpha=0.3"], BRDF_SAMPLED_MODES)],
                         ids=["lambert", "ggx"])
def test_every_mode_is_unbiased_over_16_seeds(tmp_path, courtyard, brdf, params, modes):
    # A scrambled Sobol render's own sample spread is not its error: the spread of 16
    # independent seeds is. Per pixel and channel t = (mean - reference) / (sd / 4) with 15
    # degrees of freedom, Sidak-corrected over the image, and mean t^2 near 15/13. 1024 spp: at
    # 16 the courtyard's bright texels make uniform's estimates so skewed that the t-test
    # fails under random as well (max |t| 7.8), and at 256 one-sample mis still has one pixel
    # of lambert at t = -7.6 that is gone at 1024 (skew, not bias: a bias grows in t with spp).
    # Power: over the ~500 values of the image (16 x 16, 164 object pixels), mean t^2 has a
    # standard deviation near 0.08 (Var t^2 = 3.4 at 15 dof), so a bias of 0.7 standard errors
    # in every pixel (mean t^2 1.15 (1 + 0.5)) fails the 1.7 bound; one pixel biased by 6
    # standard errors fails the Sidak bound (5.6 at this image size).
    common = ["--ibl", courtyard, "--resolution", "16", "--background", "transparent", *params]
    ref, _ = render(tmp_path, "ref", brdf, *common, "--mode", "convolution", "--convolution-definition", "4")
    mask = object_mask(ref)
    n = int(mask.sum()) * 3
    tc = t_critical(15, 1 - (1 - 0.01) ** (1 / n))
    for mode in modes:
        args = MODES[mode]
        xs = np.stack([render(tmp_path, f"{mode}{seed}", brdf, *common, *args, "--sampler", "sobol", "--samples", "1024",
                              "--seed", str(seed))[0][mask][:, :3] for seed in range(16)])
        sd = xs.std(axis=0, ddof=1)
        assert np.all(sd > 0), mode
        t = (xs.mean(axis=0) - ref[mask][:, :3]) / (sd / 4)
        assert np.max(np.abs(t)) < tc, f"{mode}: max |t| {np.max(np.abs(t)):.2f} >= {tc:.2f}"
        assert 0.75 < np.mean(t ** 2) < 1.7, f"{mode}: mean t^2 {np.mean(t ** 2):.3f}"


def rel_mse(x, ref, mask):
    return np.mean((x[mask][:, :3] - ref[mask][:, :3]) ** 2 / (ref[mask][:, :3] ** 2 + 0.01))


# The goal is -1.3 in every mode. env-is and mis met it once their lists walked the
# table along a Hilbert curve (docs/samplers.md): through the alias table, whose cell order
# and alias jumps scatter the (0, 2)-points' stratification, they measured -1.23 and -1.24
# (two seeds' mean), -1.30 and -1.34 at this test's seed.
# Measured now (one seed, 24 x 24): uniform -2.09, brdf-is -1.94, env-is -1.95, mis -1.78
# under sobol; -1.0 under random. The bound is the goal less a margin that the alias-table
# lists would still fail.
SLOPE_GOAL = -1.5


@pytest.mark.parametrize("mode", ["uniform", "brdf-is", "env-is", "mis"])
def test_sobol_converges_faster_on_a_smooth_map(tmp_path, smooth, mode):
    # Lambert under low-order spherical harmonics: relMSE against spp from 16 to 1024 falls
    # with a log-log slope of at most -1.5 under sobol and about -1 under random. One seed:
    # each image's relMSE is a mean over ~1300 pixel channels, and the mean of two seeds
    # gave the same slopes to within 0.11.
    common = ["--ibl", smooth, "--resolution", "24", "--background", "transparent"]
    ref, _ = render(tmp_path, "ref", "lambert.brdf", *common, "--mode", "convolution", "--convolution-definition", "8")
    mask = object_mask(ref)
    spps = [16, 64, 256, 1024]
    slopes = {}
    # One estimator along the ladder: mis's default allocation turns per-pixel on long renders.
    split = ["--mis-env-fraction", "0.5"] if mode == "mis" else []
    for sampler in ["random", "sobol"]:
        err = [rel_mse(render(tmp_path, f"{sampler}{spp}", "lambert.brdf", *common, "--mode", mode, *split,
                              "--sampler", sampler, "--samples", str(spp), "--seed", "1")[0], ref, mask)
               for spp in spps]
        slopes[sampler] = np.polyfit(np.log(spps), np.log(err), 1)[0]
    print(mode, "slopes", slopes)
    assert slopes["sobol"] <= SLOPE_GOAL and -1.2 < slopes["random"] < -0.8, slopes


def test_stiff_cases_have_no_nan_under_sobol(tmp_path):
    sky = np.ones((64, 128, 3), np.float32)
    sky[20:22, 63:65] = 1e8
    write_exr(tmp_path / "sun1e8.exr", sky)
    write_exr(tmp_path / "black.exr", np.zeros((32, 64, 3), np.float32))
    for env in [ENVMAPS / "sky-sun.exr", tmp_path / "black.exr", tmp_path / "sun1e8.exr"]:
        for brdf, param in [("ggx.brdf", "alpha=0.001"), ("phong.brdf", "n=1000000"), ("ward.brdf", "alpha=0.001")]:
            for mode in ["uniform", "env-is", "brdf-is", "mis"]:
                x, attrs = render(tmp_path, mode, brdf, "--ibl", env, "--mode", mode, "--resolution", "32",
                                  "--samples", "64", "--sampler", "sobol", "--param", param)
                assert attrs["brdfibl:nanCount"] == "0", (env, brdf, mode)
                assert np.all(np.isfinite(x)), (env, brdf, mode)

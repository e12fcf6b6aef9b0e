"""The variance image keeps its precision for near-equal large sample values (issue 18). Sums of
float squares minus the square of the sum cancel when the spread is below float precision of the
values (relative spread 1e-4: squares agree to 1e-8, under float's 6e-8): the variance came out
0 or noise. The squares are now taken about a per-pixel shift (each technique's first sample,
shaders/render/lib/accumulate.glsl) that resolve takes back out exactly."""
import numpy as np
import pytest

from conftest import SOURCE_DIR, read_exr, run, write_exr

BRDFS = SOURCE_DIR / "brdfs"


def render(tmp_path, name, ibl, *args):
    out = tmp_path / name
    run("brdf-render", BRDFS / "lambert.brdf", "--ibl", ibl, "--resolution", "12", "--variance", "--background",
        "transparent", "--quiet", "--export", out, *args)
    x, _ = read_exr(f"{out}.exr")
    var, _ = read_exr(f"{out}.variance.exr")
    return x, var


def test_a_spread_of_1e_4_on_1e6_keeps_its_variance(tmp_path):
    # brdf-is on lambert draws cosine-distributed directions whose sample value is the radiance
    # itself, so a map of 1e6 + 100 p and one of 100 p give the same directions and the same
    # spread of values: the second's variance (no large offset, nothing to cancel) is the true one.
    rng = np.random.default_rng(3)
    p = rng.random((32, 64, 1), np.float32).repeat(3, axis=2)
    plain, offset = tmp_path / "map-plain.exr", tmp_path / "map-offset.exr"
    write_exr(plain, 100 * p)
    write_exr(offset, 1e6 + 100 * p)
    args = ["--mode", "brdf-is", "--samples", "64", "--passes", "2", "--seed", "5"]
    x0, v0 = render(tmp_path, "plain", plain, *args)
    x1, v1 = render(tmp_path, "offset", offset, *args)
    mask = x0[..., 3] > 0
    assert mask.sum() > 64
    # The images themselves differ by the offset times lambert's albedo, to float rounding.
    difference = x1[mask][:, :3].astype(np.float64) - x0[mask][:, :3]
    assert np.ptp(difference) < 1.0
    ratio = v1[mask] / v0[mask]
    print(np.percentile(ratio, [0, 5, 50, 95, 100]))
    assert (v0[mask] > 0).all()
    assert abs(np.median(ratio) - 1) < 0.03
    assert np.mean(np.abs(ratio - 1) < 0.1) > 0.95


def test_two_sample_mis_under_a_bright_sun_matches_the_spread_over_seeds(tmp_path):
    # A 2x2-texel sun 1e8 brighter than a sky of 1: mis' environment samples nearly all land in
    # the sun with near-equal values (relative spread of the texel's cosine, about 1e-3), whose
    # squares cancelled to a variance of 0 on the lit pixels. Each technique's moments about its
    # own shift: the variance image's mean over seeds matches the spread of the pixel values over
    # 16 seeds (its own relative error about sqrt(2 / 15) per pixel, a few % over the lit pixels).
    sky = np.ones((32, 64, 3), np.float32)
    sky[10:12, 31:33] = 1e8
    ibl = tmp_path / "sun.exr"
    write_exr(ibl, sky)
    xs, vs = [], []
    for seed in range(16):
        x, v = render(tmp_path, f"s{seed}", ibl, "--mode", "mis", "--samples", "16", "--seed", str(seed))
        xs.append(x[..., :3].astype(np.float64))
        vs.append(v.astype(np.float64))
    mask = x[..., 3] > 0
    xs, vs = np.array(xs), np.array(vs)
    spread = xs.var(axis=0, ddof=1)[mask]
    reported = vs.mean(axis=0)[mask]
    lit = xs.mean(axis=0)[mask] > 1e3  # pixels that see the sun
    assert lit.sum() > 20
    ratio = reported[lit].sum() / spread[lit].sum()
    print(lit.sum(), ratio, np.median(reported[lit] / spread[lit]))
    assert abs(ratio - 1) < 0.15
    assert np.median(reported[lit] / spread[lit]) > 0.7

"""brdf-render's environment sample lists (docs/env-sampling.md, "Environment sample
lists"): env-is and mis take their environment samples from a fresh list of M
independent draws per draw, each pixel a window of distinct entries. These tests
would fail if a pixel reused an entry within a draw, if a list were not redrawn
for every draw, or if the list size were not honoured. Small images, small cubes."""
import numpy as np
import pytest

from conftest import SOURCE_DIR, read_exr, render, run

BRDFS = SOURCE_DIR / "brdfs"
ENVMAPS = SOURCE_DIR / "envmaps"


def object_mask(pixels):
    return pixels[..., 3] > 0


@pytest.fixture(scope="module")
def studio(tmp_path_factory):
    cube = tmp_path_factory.mktemp("studio") / "studio.exr"
    run("latlong2cube", ENVMAPS / "studio.exr", "-o", cube, "--face-size", "32")
    return cube


@pytest.mark.parametrize("mode", ["env-is", "mis"])
def test_a_pixels_samples_within_a_draw_are_independent(tmp_path, studio, mode):
    # M = 1024: draws of at most 16 samples, so each pass of 16 is one draw whose 16
    # environment samples (mis: 8) come from one list. The variance image (from the
    # pixel's own sample spread) must match the spread of the pixel across seeds: a
    # pixel that took an entry twice in a draw would have a true variance up to twice
    # what its samples show.
    common = ["--ibl", studio, "--resolution", "16", "--mode", mode, "--variance", "--background", "transparent",
              "--env-list-size", "1024", "--samples", "16", "--passes", "4"]
    values, variances = [], []
    for seed in range(10):
        x, attrs = render(tmp_path, f"x{seed}", "lambert.brdf", *common, "--seed", str(seed + 3))
        v, _ = read_exr(tmp_path / f"x{seed}.variance.exr")
        assert attrs["brdfibl:envSampling"] == "list" and attrs["brdfibl:envListSize"] == "1024"
        mask = object_mask(x)
        values.append(x[mask][:, :3])
        variances.append(v[mask][:, :3])
    values, variances = np.stack(values), np.stack(variances)
    ratio = values.var(axis=0, ddof=1).mean() / variances.mean()
    assert 0.8 < ratio < 1.25, ratio


def test_every_draw_gets_a_fresh_list(tmp_path, studio):
    # M = 16: one sample per draw, 16 draws per pass, 24 passes. A list kept across
    # draws would give every pixel the mean of 16 fixed entries (biased: mean z^2 in the
    # tens); a list redrawn per pass but not per draw would give a pass 16 draws with
    # replacement from 16 entries (variance ~2x the variance image: mean z^2 ~2).
    # Reference: the convolution, exact (variance 0).
    common = ["--ibl", studio, "--resolution", "16", "--variance", "--background", "transparent"]
    ref, _ = render(tmp_path, "ref", "lambert.brdf", *common, "--mode", "convolution")
    x, attrs = render(tmp_path, "x", "lambert.brdf", *common, "--mode", "env-is", "--env-list-size", "16",
                      "--samples", "16", "--passes", "24", "--seed", "9")
    v, _ = read_exr(tmp_path / "x.variance.exr")
    assert attrs["brdfibl:envListSize"] == "16" and attrs["brdfibl:spp"] == str(16 * 24)
    mask = object_mask(ref)
    sampled = mask & np.all(v[..., :3] > 0, axis=2)  # pixels facing only black texels have none
    assert sampled.sum() > 0.8 * mask.sum()
    z2 = (x[sampled][:, :3] - ref[sampled][:, :3]) ** 2 / v[sampled][:, :3]
    assert 0.6 < z2.mean() < 1.4, z2.mean()


def test_same_seed_same_list_other_seed_other_list_and_bad_sizes(tmp_path, studio):
    common = ["--ibl", studio, "--resolution", "16", "--mode", "mis", "--env-list-size", "64", "--samples", "4",
              "--background", "transparent"]
    a, _ = render(tmp_path, "a", "lambert.brdf", *common, "--seed", "5")
    b, _ = render(tmp_path, "b", "lambert.brdf", *common, "--seed", "5")
    c, _ = render(tmp_path, "c", "lambert.brdf", *common, "--seed", "6")
    assert a.tobytes() == b.tobytes()
    lit = object_mask(a) & (np.any(a[..., :3] > 0, axis=2) | np.any(c[..., :3] > 0, axis=2))
    assert lit.sum() > 50 and np.mean(a[lit][:, :3] != c[lit][:, :3]) > 0.9
    for bad in (["--env-list-size", "1000"], ["--env-list-size", "8"], ["--env-list-size", "131072"],
                ["--env-list-size", "x"], ["--mode", "brdf-is", "--env-list-size", "64"]):
        out = tmp_path / "bad"
        p = run("brdf-render", BRDFS / "lambert.brdf", "--quiet", "--ibl", studio, "--resolution", "8",
                *(["--mode", "env-is"] if "--mode" not in bad else []), *bad, "--export", out, check=False)
        assert p.returncode != 0 and len(p.stderr.strip().splitlines()) == 1, (bad, p.stderr)
        assert "--env-list-size" in p.stderr, p.stderr
        assert not (tmp_path / "bad.exr").exists()

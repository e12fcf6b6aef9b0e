"""Stiff scenes assert values, not only the absence of NaN (issue 18, item 8). Each scene
(near-delta lobes: GGX alpha 1e-3 and 1e-4, Phong n = 1e6, Ward 1e-3; a sun 1e8 brighter
than the sky; a single bright texel; a view at 89.9 degrees; a black map) is rendered by
every Monte Carlo mode and held against the convolution:
- a mode that can reach the integrand agrees by the per-pixel z-test (the summed z of all
  object pixels and channels within 4, and at least 97.5% of them within 4 standard
  errors, the pipeline's reference check), its standard error the render's variance image
  plus the reference's stated relative error;
- a mode that cannot (uniform or env-is through a near-delta lobe, uniform or brdf-is on a
  small bright light) gets the pipeline's documented verdict (docs/pipeline.md, pipeline/
  report.py "cannot reach the integrand's peak"): relMSE above 0.1 and the median pixel,
  plain or weighted by the reference's light, below 0.8 of the reference.
The test asserts the verdict of every (scene, mode), so a regression either way fails: a
reachable mode that goes biased, or an unreachable one that suddenly "agrees" (which would
mean the reference lost the peak)."""
import math

import numpy as np
import pytest

from conftest import SOURCE_DIR, read_exr, render, run, write_exr

ENVMAPS = SOURCE_DIR / "envmaps"
MODES = ["uniform", "env-is", "brdf-is", "mis"]
LUM = np.array([0.2126, 0.7152, 0.0722], np.float32)


@pytest.fixture(scope="module")
def maps(tmp_path_factory):
    d = tmp_path_factory.mktemp("stiff")
    out = {}
    out["sky-sun"] = d / "sky-sun.exr"
    run("latlong2cube", ENVMAPS / "sky-sun.exr", "-o", out["sky-sun"], "--face-size", "32")
    sky = np.ones((64, 128, 3), np.float32)
    sky[20:22, 63:65] = 1e8  # a 2x2-texel sun 1e8 brighter than the sky, 30 degrees up toward -Z
    write_exr(d / "sun-1e8.exr", sky)
    out["sun-1e8"] = d / "sun-1e8.exr"
    one = np.zeros((64, 128, 3), np.float32)
    one[24, 0] = 1e4  # a single lit texel in a black map, toward +Z (the camera's side) above the horizon
    write_exr(d / "one-texel.exr", one)
    out["one-texel"] = d / "one-texel.exr"
    write_exr(d / "black.exr", np.zeros((32, 64, 3), np.float32))
    out["black"] = d / "black.exr"
    return out


NEAR_DELTA = {"uniform": "unreachable", "env-is": "unreachable", "brdf-is": "agrees", "mis": "agrees"}
# Under a sun 1e8 brighter than the sky, env-is spends all but 1e-5 of its samples on the sun,
# so the pixels facing away from it miss the sky: unreachable as uniform and brdf-is miss the sun.
SUN = {"uniform": "unreachable", "env-is": "unreachable", "mis": "agrees"}
ONE_TEXEL = {"uniform": "unreachable", "env-is": "agrees", "brdf-is": "unreachable", "mis": "agrees"}
EVERYONE = {m: "agrees" for m in MODES}
# The convolution's own stated accuracy, relative per pixel (docs/convolution.md, "Errors"):
# added to the Monte Carlo standard error in the z-test, since near-delta lobes give brdf-is
# standard errors of 1e-5 of the pixel, below the reference's sub-cell quadrature error.
REFERENCE_RELATIVE_ERROR = 1e-3

# name: (brdf, params, map, extra brdf-render arguments, resolution, spp, expected verdicts)
SCENES = {
    # GGX's tail (D ~ alpha^2 / theta^4) carries the sun into the pixels beside its reflection,
    # up to 8% of their light, and brdf-is lands in the sun too rarely to see it (docs/pipeline.md,
    # "Near-delta references"): 8% low there at 256 and at 4096 spp, where mis agrees.
    "ggx-1e-3": ("ggx.brdf", ["alpha=0.001"], "sky-sun", [], "16", 256, {**NEAR_DELTA, "brdf-is": "under-sampled"}),
    "ggx-1e-4": ("ggx.brdf", ["alpha=0.0001"], "sky-sun", [], "8", 256, NEAR_DELTA),  # its reference is slow
    "phong-1e6": ("phong.brdf", ["n=1000000"], "sky-sun", [], "16", 256, NEAR_DELTA),
    # Ward's sample values are heavy-tailed at this width: at 256 spp brdf-is pixels of the
    # upper rows range from 0.08 to 48 times the reference, the light-weighted median below
    # 0.8 (the pipeline's "cannot reach"); mis agrees.
    "ward-1e-3": ("ward.brdf", ["alpha=0.001", "anisotropy=0"], "sky-sun", [], "16", 256,
                  {**NEAR_DELTA, "brdf-is": "unreachable"}),
    # brdf-is misses the sun on the rim pixels it lights (8% of them): too few for relMSE > 0.1.
    "sun-1e8": ("lambert.brdf", [], "sun-1e8", [], "16", 16, {**SUN, "brdf-is": "under-sampled"}),
    "one-texel": ("lambert.brdf", [], "one-texel", [], "16", 256, ONE_TEXEL),
    # A plane at 89.9 degrees: every pixel's view is 0.1 degree above the horizon (a sliver
    # of 4 rows of 4096; background pixels cost no samples). env-is spends its samples on the
    # sun, far from a lobe that looks along the horizon.
    "graze-89.9": ("ggx.brdf", ["alpha=0.3"], "sky-sun", ["--mesh", "plane", "--mesh-tilt", "89.9"], "16x4096",
                   1024, {**EVERYONE, "env-is": "under-sampled"}),
    "black": ("ggx.brdf", ["alpha=0.001"], "black", [], "16", 16, EVERYONE),
}


# The references' own arguments, finer than definition auto: at 89.9 degrees auto gives GGX 0.3
# K = 3 (0.7% low against K = 16; docs/convolution.md, the horizon's rule), the reference K = 16.
REF_ARGS = {"graze-89.9": ["--convolution-definition", "16"]}


def render_scene(tmp_path, name, scene, maps, *args):
    brdf, params, env, extra, res, _, _ = scene
    return render(tmp_path, name, brdf, *sum((["--param", p] for p in params), []), "--ibl", maps[env], *extra,
                  "--resolution", res, "--background", "transparent", *args)


def verdict(x, var, ref):
    """'agrees', 'unreachable' (the pipeline's rule) or a description of the disagreement."""
    mask = ref[..., 3] > 0
    assert mask.sum() >= 8, "too few object pixels"
    xs, rs, vs = x[mask][:, :3].astype(np.float64), ref[mask][:, :3].astype(np.float64), var[mask].astype(np.float64)
    if not np.isfinite(xs).all():
        return "non-finite pixels"
    relmse = float(np.mean((xs - rs) ** 2 / (rs ** 2 + 0.01)))
    ly, lr = xs @ LUM, rs @ LUM
    lit = lr > 0
    if lit.any():
        ratio = ly[lit] / lr[lit]
        order = np.argsort(ratio)
        weights = np.cumsum(lr[lit][order]) / lr[lit].sum()
        light_median = ratio[order][np.searchsorted(weights, 0.5)]
        if relmse > 0.1 and min(np.median(ratio), light_median) < 0.8:
            return "unreachable"
    if np.all(rs == 0):
        return "agrees" if np.all(xs == 0) else "light from a black map"
    # The Monte Carlo variance and the reference's own stated error, per pixel and channel.
    var_total = vs + (REFERENCE_RELATIVE_ERROR * rs) ** 2
    err = xs - rs
    exact = (var_total == 0) & (err == 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        z = np.where(exact, 0.0, np.abs(err) / np.sqrt(var_total))
    z_sum = err.sum() / math.sqrt(var_total.sum()) if var_total.sum() > 0 else (0.0 if np.all(err == 0) else math.inf)
    beyond = float(np.mean(z > 4))
    # As the pipeline's reference check: at least 97.5% of pixels within 4 standard errors.
    if abs(z_sum) < 4 and beyond <= 0.025:
        return "agrees"
    if z_sum <= -4:
        # Significantly less light than the reference: a bright light the samples reach too
        # rarely (the pipeline's "biased or under-sampled"), e.g. the sun in a lobe's tail.
        return "under-sampled"
    return f"disagrees: summed z {z_sum:.3g}, {100 * beyond:.2g}% of pixels beyond 4 sigma, relMSE {relmse:.3g}"


@pytest.mark.parametrize("name", list(SCENES))
def test_each_mode_agrees_or_is_reported_unreachable(tmp_path, maps, name):
    scene = SCENES[name]
    ref, _ = render_scene(tmp_path, "ref", scene, maps, "--mode", "convolution", *REF_ARGS.get(name, []))
    spp, expected = scene[5], scene[6]
    got = {}
    for mode in MODES:
        x, attrs = render_scene(tmp_path, mode, scene, maps, "--mode", mode, "--samples", str(spp), "--variance",
                                "--seed", "7")
        var, _ = read_exr(tmp_path / f"{mode}.variance.exr")
        assert attrs["brdfibl:nanCount"] == "0", mode
        got[mode] = verdict(x, var, ref)
    assert got == expected

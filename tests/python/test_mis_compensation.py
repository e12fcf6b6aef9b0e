"""mis with a MIS-compensated environment table (envcdf build --mis-compensation, Karlik
et al. 2019) stays unbiased in every allocation (issue 18, item 1). The table gives
probability 0 to every texel under the map's mean, so only BRDF samples reach those;
a pass with no BRDF sample misses them. brdf-render keeps one BRDF sample in every
two-sample pass (n_env = min(ceil(F N), N - 1) for 0 < F < 1) and refuses, with one
line and no output, the allocations that cannot have one (F = 1; two-sample with one
sample per pass). Before the fix, --samples 1 and F = 15/16 at 8 samples were 24% low
here (summed z about -870)."""
import math

import numpy as np
import pytest

from conftest import SOURCE_DIR, read_exr, run, write_exr

BRDFS = SOURCE_DIR / "brdfs"
ENVMAPS = SOURCE_DIR / "envmaps"


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """sky-sun at 16 faces, its compensated table, and the lambert sphere's convolution at K = 8."""
    d = tmp_path_factory.mktemp("comp")
    cube, cdf = d / "sky16.exr", d / "comp.envcdf"
    run("latlong2cube", ENVMAPS / "sky-sun.exr", "-o", cube, "--face-size", "16")
    run("envcdf", "build", cube, "-o", cdf, "--mis-compensation")
    run("brdf-render", BRDFS / "lambert.brdf", "--ibl", cube, "--mode", "convolution", "--convolution-definition",
        "8", "--resolution", "8", "--background", "transparent", "--quiet", "--export", d / "ref")
    ref, _ = read_exr(d / "ref.exr")
    return cube, cdf, ref


def render_mis(tmp_path, scene, name, *args):
    cube, cdf, _ = scene
    out = tmp_path / name
    proc = run("brdf-render", BRDFS / "lambert.brdf", "--ibl", cube, "--cdf", cdf, "--mode", "mis", "--resolution",
               "8", "--background", "transparent", "--variance", "--quiet", "--export", out, *args, check=False)
    return proc, out


@pytest.mark.parametrize("args,env_per_pass", [
    (["--samples", "8", "--mis-env-fraction", "0.9375"], 7),  # ceil(7.5) = 8 lowered to 7
    (["--samples", "2", "--mis-env-fraction", "0.9"], 1),
    (["--samples", "8", "--mis-env-fraction", "auto"], None),  # the probe's F, then the same rule
    (["--samples", "1", "--mis-sampling", "one-sample", "--mis-env-fraction", "0.9375"], None),
    (["--samples", "2", "--mis-env-fraction", "0.5"], 1),
])
def test_every_allowed_allocation_agrees_with_the_convolution(tmp_path, scene, args, env_per_pass):
    _, _, ref = scene
    samples = int(args[1])
    proc, out = render_mis(tmp_path, scene, "x", *args, "--passes", str(2048 // samples), "--seed", "3")
    assert proc.returncode == 0, proc.stderr
    x, attrs = read_exr(f"{out}.exr")
    var, _ = read_exr(f"{out}.variance.exr")
    if env_per_pass is not None:
        assert int(attrs["brdfibl:misEnvSamplesPerPass"]) == env_per_pass
    if attrs["brdfibl:misSampling"] == "two-sample":
        assert int(attrs["brdfibl:misEnvSamplesPerPass"]) < samples  # a BRDF sample in every pass
    mask = ref[..., 3] > 0
    err = x[mask][:, :3] - ref[mask][:, :3]
    z = err.sum() / math.sqrt(var[mask].sum())
    assert abs(z) < 4, (z, err.sum() / ref[mask][:, :3].sum())


@pytest.mark.parametrize("args", [
    ["--samples", "1"],
    ["--samples", "1", "--mis-env-fraction", "auto"],
    ["--samples", "8", "--mis-env-fraction", "1"],
    ["--samples", "8", "--mis-env-fraction", "1", "--mis-sampling", "one-sample"],
])
def test_allocations_without_a_brdf_sample_are_refused(tmp_path, scene, args):
    proc, out = render_mis(tmp_path, scene, "bad", *args)
    assert proc.returncode == 64, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "compensated" in lines[0], proc.stderr
    assert not list(tmp_path.glob("bad*"))


def test_an_uncompensated_table_keeps_env_only_passes(tmp_path, scene):
    # Without compensation every lit texel has a probability: F = 1 and one sample stay allowed and unbiased.
    cube, _, ref = scene
    out = tmp_path / "plain"
    run("brdf-render", BRDFS / "lambert.brdf", "--ibl", cube, "--mode", "mis", "--mis-env-fraction", "0.5",
        "--resolution", "8", "--background", "transparent", "--variance", "--quiet", "--samples", "1", "--passes",
        "1024", "--export", out)
    x, attrs = read_exr(f"{out}.exr")
    var, _ = read_exr(f"{out}.variance.exr")
    assert attrs["brdfibl:misEnvSamplesPerPass"] == "1"
    mask = ref[..., 3] > 0
    z = (x[mask][:, :3] - ref[mask][:, :3]).sum() / math.sqrt(var[mask].sum())
    assert abs(z) < 4, z
    assert np.isfinite(x).all()


def test_a_one_texel_sun_at_2048_faces_agrees_with_the_convolution(tmp_path):
    # Issue 18, item 2, at the render: a black 2048-face cube but for one texel, its compensated
    # table giving that texel probability 1, so every environment sample is drawn from it. A sample
    # whose radiance and pdf came from a lookup at its direction rounded onto a black neighbour
    # (probability 0) in about 1e-5 of the list's entries, each taking 1/n of a pixel's light:
    # with the drawn texel's own lookup restored to the direction, the sum over the lit pixels was
    # 9.5e-5 low, summed z -5.2 (RUNS 256 x 64 spp); now -0.3. Both at 128 passes here. The
    # 2048-face cube and table take about 2 GB of memory in brdf-render.
    face = 2048
    strip = np.zeros((face, 6 * face, 3), np.float32)
    strip[face // 4, 4 * face + face // 2 + face // 8] = 1e4  # on +Z: up and right of the sphere's centre
    cube, cdf = tmp_path / "sun2048.exr", tmp_path / "sun2048.envcdf"
    write_exr(cube, strip, {"brdfibl:cubeLayout": "strip", "brdfibl:faceOrder": "+X -X +Y -Y +Z -Z"})
    del strip
    run("envcdf", "build", cube, "-o", cdf, "--mis-compensation")
    common = ["--ibl", cube, "--resolution", "8", "--background", "transparent", "--quiet"]
    run("brdf-render", BRDFS / "lambert.brdf", *common, "--mode", "convolution", "--convolution-definition", "4",
        "--export", tmp_path / "ref")
    run("brdf-render", BRDFS / "lambert.brdf", *common, "--cdf", cdf, "--mode", "mis", "--samples", "256",
        "--passes", "128", "--variance", "--export", tmp_path / "mis")
    ref, _ = read_exr(tmp_path / "ref.exr")
    x, _ = read_exr(tmp_path / "mis.exr")
    var, _ = read_exr(tmp_path / "mis.variance.exr")
    lit = (ref[..., 3] > 0) & (ref[..., 0] > 0)
    assert lit.sum() >= 32
    err = x[lit][:, 0].astype(np.float64) - ref[lit][:, 0]  # a white sun: one channel
    assert (var[lit][:, 0] > 0).all()
    z = err.sum() / math.sqrt(var[lit][:, 0].astype(np.float64).sum())
    print(lit.sum(), z, err.sum() / ref[lit][:, 0].sum())
    assert abs(z) < 4

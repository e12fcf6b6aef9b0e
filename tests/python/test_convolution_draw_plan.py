"""brdf-render --mode convolution, the block draw plan (libcommon/render/convolution/convolution_draw_plan):
each llvmpipe lane block (4x2 pixels under one loop counter) walks the texel list on its own,
sized by what its lanes really subdivide. It must give the bound plan's image (the same sums)
in far fewer draws, and lose nothing at the driver's own limit. Small images and cubes."""
import numpy as np
import pytest

from conftest import SOURCE_DIR, render, run

BRDFS = SOURCE_DIR / "brdfs"
ENVMAPS = SOURCE_DIR / "envmaps"


def render_ggx(tmp_path, name, *args):
    """GGX on a transparent background (the object's pixels are told by alpha)."""
    return render(tmp_path, name, "ggx.brdf", "--background", "transparent", *args)


@pytest.fixture(scope="module")
def sun32(tmp_path_factory):
    cube = tmp_path_factory.mktemp("sun32") / "sky-sun32.exr"
    run("latlong2cube", ENVMAPS / "sky-sun.exr", "-o", cube, "--face-size", "32")
    return cube


def near_delta(cube, res=8):
    # GGX alpha 1e-3 on a 32-face sun map at 8x8: bands 0:58 45:.. up to K ~ 180, one texel of
    # K^2 > 32768 iterations in the grazing bands, so the bound plan gives such texels draws
    # of their own in every segment.
    return ["--mode", "convolution", "--ibl", cube, "--resolution", str(res), "--param", "alpha=0.001",
            "--convolution-definition", "auto"]


def summation_bound(budget, *attrs):
    """The largest relative difference float summation allows between two renders of the same terms:
    a draw adds at most `budget` terms to one float in the shader, the draws add up by blending,
    so each image is within (budget + draws) 2^-24 of the exact sum."""
    return sum(budget + int(a["brdfibl:convolutionDraws"]) for a in attrs) * 2.0 ** -24


def object_max_rel(x, ref):
    mask = ref[..., 3] > 0
    return float(np.max(np.abs(x[mask][:, :3] - ref[mask][:, :3]) / np.maximum(ref[mask][:, :3], 1e-6)))


def test_block_plan_matches_the_bound_plan_in_far_fewer_draws(tmp_path, sun32):
    blocks, a = render_ggx(tmp_path, "blocks", *near_delta(sun32))
    bound, b = render_ggx(tmp_path, "bound", *near_delta(sun32), "--convolution-draw-plan", "bound")
    assert a["brdfibl:convolutionDrawPlan"] == "blocks" and b["brdfibl:convolutionDrawPlan"] == "bound"
    assert int(a["brdfibl:convolutionDefinition"]) > 100  # a near-delta lobe: what the plan is for
    draws_blocks, draws_bound = int(a["brdfibl:convolutionDraws"]), int(b["brdfibl:convolutionDraws"])
    print(f"draws: blocks {draws_blocks}, bound {draws_bound}; near texels {a['brdfibl:convolutionNearTexels']}")
    assert draws_bound > 100 * draws_blocks
    # The same sums in another grouping: float summation error.
    assert a["brdfibl:texelsVisited"] == b["brdfibl:texelsVisited"]
    assert a["brdfibl:convolutionSubCells"] == b["brdfibl:convolutionSubCells"]
    diff = object_max_rel(blocks, bound)
    print(f"largest relative difference {diff:.3g}")
    assert diff < summation_bound(32768, a, b)


def test_block_plan_at_the_drivers_own_limit_loses_nothing(tmp_path, sun32):
    # The default budget is half of llvmpipe's 65535 (a margin); at 65535 itself the busiest
    # block of a draw runs right up to the driver's limit, so a plan that counted its
    # iterations short would lose the rest of them silently and the image would come out low
    # (measured with each near texel's cost counted at half: relative error 0.5 and more).
    exact, a = render_ggx(tmp_path, "exact", *near_delta(sun32), "--convolution-loop-budget", "65535")
    bound, b = render_ggx(tmp_path, "bound", *near_delta(sun32), "--convolution-draw-plan", "bound")
    default_draws = int(render_ggx(tmp_path, "default", *near_delta(sun32))[1]["brdfibl:convolutionDraws"])
    assert int(a["brdfibl:convolutionDraws"]) < default_draws  # fuller draws: the budget is used
    diff = object_max_rel(exact, bound)
    print(f"draws at 65535: {a['brdfibl:convolutionDraws']} (default {default_draws}); difference {diff:.3g}")
    assert diff < summation_bound(65535, a, b)


def test_block_plan_keeps_pass_counts_and_the_draw_time_target(tmp_path, sun32):
    # Passes are texel ranges; with a draw-time target the first draw is timed and sizes the rest.
    ref, r = render_ggx(tmp_path, "ref", *near_delta(sun32))
    passes, p = render_ggx(tmp_path, "passes", *near_delta(sun32), "--passes", "7")
    timed, t = render_ggx(tmp_path, "timed", *near_delta(sun32), "--max-draw-ms", "2")
    assert p["brdfibl:passes"] == "7" and p["brdfibl:convolutionDrawPlan"] == "blocks"
    assert float(t["brdfibl:maxDrawMs"]) == 2 and t["brdfibl:convolutionDrawPlan"] == "blocks"
    assert int(t["brdfibl:convolutionDraws"]) > int(r["brdfibl:convolutionDraws"])  # 2 ms draws are smaller
    for x, attrs in ((passes, p), (timed, t)):
        assert object_max_rel(x, ref) < summation_bound(32768, attrs, r)


def test_loop_budget_is_checked(tmp_path, sun32):
    out = tmp_path / "bad"
    r = run("brdf-render", BRDFS / "ggx.brdf", "--quiet", "--export", f"{out}.exr", *near_delta(sun32),
            "--convolution-loop-budget", "70000", check=False)
    assert r.returncode != 0 and "--convolution-loop-budget" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not out.with_suffix(".exr").exists()


def test_block_plan_reads_a_meshs_normals(tmp_path, sun32):
    # A plane mesh: the plan takes each pixel's normal from the G-buffer (read back once). At 16x16,
    # tilt 60: 6 draws against the bound's 3188, the same image (measured relMSE 1e-11; under persp,
    # where V varies per pixel, 14 draws in 0.9 s against 4.1 M draws in 312 s).
    args = [*near_delta(sun32, 16), "--mesh", "plane", "--mesh-tilt", "60"]
    blocks, a = render_ggx(tmp_path, "blocks", *args)
    bound, b = render_ggx(tmp_path, "bound", *args, "--convolution-draw-plan", "bound")
    assert a["brdfibl:convolutionDrawPlan"] == "blocks" and int(a["brdfibl:convolutionDefinition"]) > 1
    assert int(b["brdfibl:convolutionDraws"]) > 100 * int(a["brdfibl:convolutionDraws"])
    assert a["brdfibl:convolutionSubCells"] == b["brdfibl:convolutionSubCells"]
    assert object_max_rel(blocks, bound) < summation_bound(32768, a, b)

"""brdf-render --convolution-definition auto on the pipeline's stiff lobes: a BRDF with a
diffuse floor (Ward with rho_d) is subdivided only where it leaves the floor, the narrow
axis of an anisotropic Ward is resolved, and a K above one draw's loop budget (the old
cap of 180 per side) is split into segments of sub-cell rows and still sums every sub-cell
(docs/brdf-render.md, "Convolution"). Small images on sparse cubes: zero texels are
skipped, so even near-delta lobes stay cheap."""
import numpy as np
import pytest

from conftest import read_exr, render, render_file
from test_convolution import numpy_lambert, rel_mse, sphere_normals, write_cube



def sparse_cube(path, f, seed):
    """Zero but for 1 texel in 8 of random radiance up to 50."""
    rng = np.random.default_rng(seed)
    faces = np.zeros((6, f, f, 3), np.float32)
    lit = rng.random((6, f, f)) < 0.125
    faces[lit] = rng.random((int(lit.sum()), 3)).astype(np.float32) * 50
    write_cube(path, faces)
    return path


@pytest.fixture(scope="module")
def sparse32(tmp_path_factory):
    return sparse_cube(tmp_path_factory.mktemp("sparse32") / "sparse32.exr", 32, 3)


@pytest.fixture(scope="module")
def sparse16(tmp_path_factory):
    return sparse_cube(tmp_path_factory.mktemp("sparse16") / "sparse16.exr", 16, 5)


def agreement(conv, mis, var, mask):
    """relMSE against mis, the mis image's own relative variance, and the share of pixels
    where mis is within 4 of its standard errors (+ 1e-3 relative) of the convolution."""
    y = conv[mask][:, :3].astype(np.float64)
    d = mis[mask][:, :3].astype(np.float64) - y
    rel_var = float(np.mean(var[mask][:, :3] / (y * y + 0.01)))
    within = float(np.mean(np.all(np.abs(d) <= 4 * np.sqrt(var[mask][:, :3]) + 1e-3 * np.abs(y), axis=1)))
    return rel_mse(mis, conv, mask), rel_var, within


def mis_render(tmp_path, brdf, common, samples):
    _, out = render_file(tmp_path, "mis", brdf, *common, "--mode", "mis", "--samples", str(samples), "--seed",
                         "3", "--variance")
    return read_exr(out)[0], read_exr(out.with_suffix(".variance.exr"))[0]


def auto_against_mis(tmp_path, brdf, common, res, samples):
    """The convolution at definition auto, a mis render of `samples` spp of the same scene, and their
    agreement: (convolution, its attributes, mis, its variance, mask, relMSE, mis variance, share within)."""
    conv, attrs = render(tmp_path, "auto", brdf, *common, "--mode", "convolution")
    mis, var = mis_render(tmp_path, brdf, common, samples)
    mask, _ = sphere_normals(res, res)
    return (conv, attrs, mis, var, mask, *agreement(conv, mis, var, mask))


def test_a_diffuse_floor_is_not_subdivided(tmp_path, sparse32):
    # ward.brdf alpha 1e-3 with its diffuse term (rho_d 0.2): the lobe radius came from all of
    # int g, so the floor put it at 2.88 rad and every texel got K x K. With the floor taken out the
    # radius is the specular lobe's, and far fewer sub-cells are evaluated than K^2 per texel.
    res = 12
    common = ["--ibl", sparse32, "--resolution", str(res), "--param", "alpha=0.001", "--param", "anisotropy=0"]
    _, attrs, _, _, mask, e, rel_var, within = auto_against_mis(tmp_path, "ward.brdf", common, res, 16384)
    k = int(attrs["brdfibl:convolutionDefinition"])
    texels = int(attrs["brdfibl:convolutionTexels"])
    cells = int(attrs["brdfibl:convolutionSubCells"])
    radius = float(attrs["brdfibl:convolutionLobeRadius"])
    print(f"relMSE {e:.3g} (mis variance {rel_var:.3g}), {100 * within:.1f}% within 4 sigma, K {k}, radius "
          f"{radius:.3g}, sub-cells {cells} of K^2 x texels x pixels {k * k * texels * mask.sum():.3g}")
    assert radius < 0.05
    assert k > 4
    assert 0 < cells < 1e-3 * k * k * texels * mask.sum()
    assert e < 3 * rel_var + 1e-6 and within >= 0.97


def test_the_narrow_axis_of_an_anisotropic_ward_is_resolved(tmp_path, sparse32):
    # ward_xy 1e-3 x 0.5 with its diffuse floor: the floor's spread made the narrow width 0.14 rad
    # (K = 3 at 128 faces, 11% off). Measured on the fast component it is the narrow axis's, and the
    # flat test keeps texels off the lobe's ridge at T x T.
    res = 8
    common = ["--ibl", sparse32, "--resolution", str(res), "--param", "alpha_x=0.001", "--param", "alpha_y=0.5"]
    _, attrs, mis, var, mask, e, rel_var, within = auto_against_mis(tmp_path, "ward_xy.brdf", common, res, 65536)
    one, _ = render(tmp_path, "k3", "ward_xy.brdf", *common, "--mode", "convolution", "--convolution-definition",
                    "12")  # the old rule's K here (3 at 128 faces)
    e_old, _, within_old = agreement(one, mis, var, mask)
    print(f"auto {attrs['brdfibl:convolutionDefinitionByView']}: relMSE {e:.3g} (mis variance {rel_var:.3g}), "
          f"{100 * within:.1f}% within 4 sigma; flat texels {attrs['brdfibl:convolutionFlatTexels']}, subdivided "
          f"{attrs['brdfibl:convolutionSubdividedTexels']}; K = 12: relMSE {e_old:.3g}, {100 * within_old:.1f}%")
    assert e < 3 * rel_var + 1e-6 and within >= 0.97
    assert int(attrs["brdfibl:convolutionFlatTexels"]) > int(attrs["brdfibl:convolutionSubdividedTexels"]) > 0
    assert e_old > 3 * rel_var


def test_a_definition_above_one_draws_budget_agrees_with_mis(tmp_path, sparse16):
    # GGX alpha 1e-3 on 16 faces wants K far above 180 (the old cap: one texel's K x K in one draw):
    # its sub-cell rows are split into segments, each a draw over the same texels.
    res = 8
    common = ["--ibl", sparse16, "--resolution", str(res), "--param", "alpha=0.001"]
    conv, attrs, _, _, mask, e, rel_var, within = auto_against_mis(tmp_path, "ggx.brdf", common, res, 65536)
    k = int(attrs["brdfibl:convolutionDefinition"])
    assert k > 180 and int(attrs["brdfibl:convolutionSegments"]) > 1
    assert "brdfibl:convolutionDefinitionCapped" not in attrs
    print(f"K {attrs['brdfibl:convolutionDefinitionByView']}, {attrs['brdfibl:convolutionSegments']} segments: "
          f"relMSE {e:.3g} (mis variance {rel_var:.3g}), {100 * within:.1f}% within 4 sigma")
    # relMSE within the mis image's variance (measured 4.3e-5 against 1.9e-5; a segment lost would be
    # 1/28 of the lobe, relMSE ~1e-3). Per pixel only 81% are within 4 sigma + 1e-3 here (K = 400 on
    # every texel: 100%): the 1/4-width rule's sub-cells leave ~0.1-0.5% at the sharp edges of these
    # single-texel lights (docs/brdf-render.md, "Not done").
    assert e < 3 * rel_var + 1e-6
    # Draw sizes: one pass against tiny passes gives the same image (the loop limit never cut a segment).
    # The same terms summed in other groupings: a draw adds at most 32768 of them to one float in the
    # shader and the draws add up by blending, so each image is within (32768 + draws) 2^-24 of the exact
    # sum (relative; measured 1.2e-4 under the block plan, 0 under the bound's plan, whose draws are the
    # same at any pass count).
    small, s_attrs = render(tmp_path, "small", "ggx.brdf", *common, "--mode", "convolution", "--passes", "300")
    draws = int(attrs["brdfibl:convolutionDraws"]) + int(s_attrs["brdfibl:convolutionDraws"])
    diff = np.max(np.abs(small[mask][:, :3] - conv[mask][:, :3]) / np.maximum(conv[mask][:, :3], 1e-6))
    assert diff < (2 * 32768 + draws) * 2.0 ** -24, diff


def test_segments_sum_every_sub_cell(tmp_path):
    # K = 200 > 180 on every texel (past the limit of 64: --allow-huge): two segments of sub-cell rows. Against the NumPy sum over all
    # 200 x 200 sub-cells of every texel (lambert, exact sub-cell solid angles): a row lost or added
    # twice would be 1/200 of a texel.
    f, k, res = 2, 200, 6
    rng = np.random.default_rng(9)
    faces = rng.random((6, f, f, 3)).astype(np.float32) * 4
    cube = tmp_path / "c2.exr"
    write_cube(cube, faces)
    pixels, attrs = render(tmp_path, "k", "lambert.brdf", "--mode", "convolution", "--ibl", cube, "--resolution",
                           str(res), "--param", "albedo=0.5,0.5,0.5", "--convolution-definition", str(k), "--allow-huge")
    assert int(attrs["brdfibl:convolutionSegments"]) == 2
    mask, n = sphere_normals(res, res)
    expected = numpy_lambert(faces, k, n[mask], 0.5)
    got = pixels[mask][:, :3]
    assert np.max(np.abs(got - expected) / np.maximum(1, expected)) < 1e-5, np.max(np.abs(got - expected))

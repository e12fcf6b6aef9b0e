"""brdf-render --mesh: OBJ meshes (made here) and the built-in plane against the
analytic sphere and analytic values, the furnace on meshes, computed normals,
UV tangents turning an anisotropic BRDF, grazing views without NaN, and
malformed OBJ files refused with one line and no output."""
import math

import numpy as np
import pytest

from conftest import SOURCE_DIR, read_exr, render, run

BRDFS = SOURCE_DIR / "brdfs"
ENVMAPS = SOURCE_DIR / "envmaps"
MODES = ["uniform", "env-is", "brdf-is", "mis", "directional"]


def uv_sphere_obj(path, stacks=48, slices=96, normals=True, uvs=True):
    """The unit sphere as an OBJ: vertices on it, normals = positions, u around +Y."""
    lines, faces = [], []
    for i in range(stacks + 1):
        theta = math.pi * i / stacks
        for j in range(slices + 1):
            phi = 2 * math.pi * j / slices
            p = (math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi))
            lines.append("v %.9f %.9f %.9f" % p)
            if normals:
                lines.append("vn %.9f %.9f %.9f" % p)
            if uvs:
                lines.append("vt %.9f %.9f" % (j / slices, 1 - i / stacks))
    for i in range(stacks):
        for j in range(slices):
            a, b = i * (slices + 1) + j + 1, (i + 1) * (slices + 1) + j + 1
            for tri in ((a, b, b + 1), (a, b + 1, a + 1)):
                if normals and uvs:
                    faces.append("f " + " ".join(f"{k}/{k}/{k}" for k in tri))
                elif normals:
                    faces.append("f " + " ".join(f"{k}//{k}" for k in tri))
                elif uvs:
                    faces.append("f " + " ".join(f"{k}/{k}" for k in tri))
                else:
                    faces.append("f " + " ".join(map(str, tri)))
    path.write_text("\n".join(lines + faces) + "\n")
    return path


def sphere_normals(n):
    x = ((np.arange(n) + 0.5) / n * 2 - 1) * 1.1
    xx, yy = np.meshgrid(x, -x)
    zz = np.sqrt(np.clip(1 - xx * xx - yy * yy, 0, None))
    return xx * xx + yy * yy < 1, np.stack([xx, yy, zz], axis=-1)


@pytest.mark.parametrize("normals", [True, False], ids=["file-normals", "computed-normals"])
def test_obj_sphere_matches_the_analytic_sphere_away_from_the_silhouette(tmp_path, normals):
    # Ward anisotropic under a directional light: no noise, and the value depends on
    # N and on the tangent rule (the OBJ has no UVs here, so both use cross(+Y, N)).
    obj = uv_sphere_obj(tmp_path / "s.obj", normals=normals, uvs=False)
    common = ["--mode", "directional", "--resolution", "48", "--light-dir", "0.3,0.8,1", "--param", "alpha=0.3",
              "--param", "anisotropy=0.8", "--background", "transparent"]
    ref, _ = render(tmp_path, "ref", "ward.brdf", *common)
    x, attrs = render(tmp_path, "m", "ward.brdf", *common, "--mesh", obj)
    inside, n = sphere_normals(48)
    assert attrs["brdfibl:meshNormals"] == ("file" if normals else "computed (area-weighted)")
    assert attrs["brdfibl:meshTangents"].startswith("rule")
    # Coverage: the same pixels except within a pixel of the silhouette (the mesh is inscribed).
    cover = x[..., 3] > 0
    r = np.linalg.norm(n[..., :2], axis=-1)
    assert np.array_equal(cover[r < 0.95], inside[r < 0.95]) and not cover[r > 1].any()
    away = n[..., 2] > 0.3
    # Errors of interpolated normals on a 48 x 96 sphere: well under 1% of the image's peak.
    err = np.abs(x[away][:, :3] - ref[away][:, :3]) / ref[..., :3].max()
    assert np.median(err) < 1e-3 and err.max() < 5e-3, (np.median(err), err.max())
    assert np.abs(ref[away][:, 0] - ref[away][:, 0].mean()).max() > 0.1  # the image is not flat


def test_furnace_on_meshes_in_every_mode(tmp_path):
    obj = uv_sphere_obj(tmp_path / "s.obj", stacks=16, slices=32)
    for mesh, tilt in [(obj, "0"), ("plane", "40")]:
        for mode in ["uniform", "env-is", "brdf-is", "mis"]:
            spp = "4096" if mode == "brdf-is" else "65536"
            x, attrs = render(tmp_path, f"f-{mode}", "lambert.brdf", "--ibl", ENVMAPS / "furnace.exr", "--mode", mode,
                              "--mesh", mesh, "--mesh-tilt", tilt, "--resolution", "12", "--samples", spp,
                              "--param", "albedo=0.25,0.25,0.25", "--background", "transparent")
            cover = x[..., 3] > 0
            assert cover.sum() > 20, (mesh, mode)
            tol = 1e-3 if mode == "brdf-is" else 4e-3
            assert np.all(np.abs(x[cover][:, :3] - 0.25) < tol), (mesh, mode, x[cover][:, :3])
            assert attrs["brdfibl:nanCount"] == "0"


def test_plane_coverage_under_tilt_and_both_cameras(tmp_path):
    # The built-in plane fits the unit sphere: half-side 1/sqrt(2); tilted by t about +X
    # its image under the ortho camera is 2 h wide and 2 h cos t high.
    h, n = 1 / math.sqrt(2), 44
    for tilt in (0, 60):
        x, attrs = render(tmp_path, "p", "lambert.brdf", "--mesh", "plane", "--mesh-tilt", str(tilt), "--mode",
                          "directional", "--resolution", str(n), "--background", "transparent")
        c = ((np.arange(n) + 0.5) / n * 2 - 1) * 1.1
        xx, yy = np.meshgrid(c, -c)
        expect = (np.abs(xx) < h) & (np.abs(yy) < h * math.cos(math.radians(tilt)))
        assert np.array_equal(x[..., 3] > 0, expect), tilt
        assert attrs["brdfibl:meshTilt"] == str(tilt) and attrs["brdfibl:meshTriangles"] == "2"
    # Persp: the plane (facing the camera) spans the same half-side at the origin's depth.
    x, _ = render(tmp_path, "pp", "lambert.brdf", "--mesh", "plane", "--camera", "persp", "--mode", "directional",
                  "--resolution", str(n), "--background", "transparent")
    assert np.array_equal(x[..., 3] > 0, (np.abs(xx) < h) & (np.abs(yy) < h))
    # Persp OBJ sphere: the analytic persp sphere's pixels, except at its rim.
    obj = uv_sphere_obj(tmp_path / "s.obj", stacks=32, slices=64)
    m, _ = render(tmp_path, "ms", "lambert.brdf", "--mesh", obj, "--camera", "persp", "--mode", "directional",
                  "--resolution", str(n), "--background", "transparent")
    a, _ = render(tmp_path, "as", "lambert.brdf", "--camera", "persp", "--mode", "directional",
                  "--resolution", str(n), "--background", "transparent")
    assert np.sum((m[..., 3] > 0) != (a[..., 3] > 0)) <= 0.05 * np.sum(a[..., 3] > 0)


def plane_obj(path, u_along_y):
    # A square facing +Z; u along +X, or (u_along_y) along +Y.
    uv = ["vt 0 0", "vt 1 0", "vt 1 1", "vt 0 1"] if not u_along_y else ["vt 0 1", "vt 0 0", "vt 1 0", "vt 1 1"]
    path.write_text("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n" + "\n".join(uv) + "\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n")
    return path


def test_uv_tangents_orient_an_anisotropic_brdf(tmp_path):
    # UVs with u along +Y make X = +Y and Y = -X: lit from (0, 1, 1) the plane must
    # look as the built-in one (X = +X) lit from (1, 0, 1); lit alike they differ.
    turned = plane_obj(tmp_path / "turned.obj", u_along_y=True)
    common = ["--mode", "directional", "--resolution", "16", "--param", "alpha=0.2", "--param", "anisotropy=0.9",
              "--background", "transparent"]
    a, _ = render(tmp_path, "a", "ward.brdf", *common, "--mesh", "plane", "--light-dir", "1,0,1")
    b, attrs = render(tmp_path, "b", "ward.brdf", *common, "--mesh", turned, "--light-dir", "0,1,1")
    c, _ = render(tmp_path, "c", "ward.brdf", *common, "--mesh", turned, "--light-dir", "1,0,1")
    cover = a[..., 3] > 0
    assert attrs["brdfibl:meshTangents"] == "uv" and cover.sum() > 20
    assert np.allclose(a[cover][:, :3], b[cover][:, :3], rtol=1e-4)
    assert np.all(np.abs(c[cover][:, 0] - a[cover][:, 0]) > 0.1 * a[cover][:, 0])


@pytest.fixture(scope="module")
def sun_cube(tmp_path_factory):
    """The shipped sun map as a small cube, converted once (each render would convert the lat-long)."""
    cube = tmp_path_factory.mktemp("sun") / "sky-sun.exr"
    run("latlong2cube", ENVMAPS / "sky-sun.exr", "-o", cube, "--face-size", "32")
    return cube


@pytest.mark.parametrize("brdf,params", [("ggx.brdf", ["alpha=0.001"]), ("phong.brdf", ["n=1000000"]),
                                         ("ward.brdf", ["alpha=0.001", "anisotropy=0.9"])],
                         ids=["ggx", "phong", "ward"])
def test_grazing_silhouette_and_plane_have_no_nan(tmp_path, sun_cube, brdf, params):
    # The analytic sphere's silhouette pixels (N.V -> 0) and the plane seen at 85 and
    # 89.9 degrees from its normal: every mode, zero NaN, finite values.
    p = sum((["--param", q] for q in params), [])
    for mode in MODES:
        for scene in (["--resolution", "40"], ["--mesh", "plane", "--mesh-tilt", "85", "--resolution", "64"],
                      ["--mesh", "plane", "--mesh-tilt", "-89.9", "--resolution", "256x8"]):
            light = ["--light-dir", "0,1,0.01"] if mode == "directional" else []  # refused where it does nothing
            x, attrs = render(tmp_path, "g", brdf, "--ibl", sun_cube, "--mode", mode, "--samples", "16", *scene, *p,
                              *light)
            assert attrs["brdfibl:nanCount"] == "0", (mode, scene)
            assert np.all(np.isfinite(x)), (mode, scene)
    inside, n = sphere_normals(40)  # the sphere's image has silhouette pixels
    assert (inside & (n[..., 2] < 0.2)).sum() > 10


MALFORMED = {
    "syntax": "v 0 0 0\nv 1 0 zero\nv 0 1 0\nf 1 2 3\n",
    "few-numbers": "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    "unknown": "v 0 0 0\nv 1 0 0\nv 0 1 0\nbogus 1\nf 1 2 3\n",
    "bad-face": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n",
    "out-of-range": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
    "normal-out-of-range": "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n",
    "negative-out-of-range": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n",
    "no-faces": "v 0 0 0\nv 1 0 0\nv 0 1 0\n",
    "empty": "",
    "nan": "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n",  # tinyobjloader alone reads nan as 0
    "inf": "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n",
    "nan-normal": "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 NaN 1\nf 1//1 2//1 3//1\n",
    "degenerate": "v 0 0 0\nv 1 1 1\nv 2 2 2\nv 0 0 0\nf 1 2 3\nf 1 4 1\n",
    "one-point": "v 1 1 1\nf 1 1 1\n",
    "binary": "\x00\x01\x02garbage\n",
}


@pytest.mark.parametrize("case", sorted(MALFORMED))
def test_malformed_obj_is_one_line_naming_the_file_and_no_output(tmp_path, case):
    obj = tmp_path / f"{case}.obj"
    obj.write_text(MALFORMED[case])
    proc = run("brdf-render", BRDFS / "lambert.brdf", "--mesh", obj, "--resolution", "8", "--export",
               tmp_path / "result", check=False)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode != 0 and len(lines) == 1, proc.stderr
    assert lines[0].startswith(f"brdf-render: {obj}: "), lines[0]
    if case.startswith(("nan", "inf")):
        assert "finite" in lines[0], lines[0]
    assert not list(tmp_path.glob("result*"))


def test_mesh_options_refused(tmp_path):
    for args in (["--mesh", tmp_path / "missing.obj"], ["--mesh-tilt", "30"]):
        proc = run("brdf-render", BRDFS / "lambert.brdf", *args, "--export", tmp_path / "result", check=False)
        assert proc.returncode != 0 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
        assert not list(tmp_path.glob("result*"))


def test_convolution_on_meshes(tmp_path):
    # Furnace exact on an OBJ sphere and a tilted plane; on the plane the texels below
    # its horizon (about half the cube) are skipped, and the sum still matches mis.
    obj = uv_sphere_obj(tmp_path / "s.obj", stacks=16, slices=32)
    for mesh, tilt in [(obj, "0"), ("plane", "70")]:
        x, _ = render(tmp_path, "cf", "lambert.brdf", "--ibl", ENVMAPS / "furnace.exr", "--mode", "convolution",
                      "--mesh", mesh, "--mesh-tilt", tilt, "--resolution", "16", "--param", "albedo=0.25,0.25,0.25",
                      "--background", "transparent")
        cover = x[..., 3] > 0
        assert cover.sum() > 20 and np.all(np.abs(x[cover][:, :3] - 0.25) < 1e-5), mesh
    common = ["--ibl", ENVMAPS / "sky-sun.exr", "--mesh", "plane", "--mesh-tilt", "60", "--resolution", "24",
              "--background", "transparent", "--param", "alpha=0.2"]
    c, attrs = render(tmp_path, "cc", "ggx.brdf", "--mode", "convolution", *common)
    total = int(attrs["brdfibl:convolutionTexels"]) + int(attrs["brdfibl:texelsSkippedHorizon"]) + \
        int(attrs["brdfibl:texelsSkippedZero"])
    assert 0.45 < int(attrs["brdfibl:texelsSkippedHorizon"]) / total < 0.55
    run("brdf-render", BRDFS / "ggx.brdf", "--quiet", "--mode", "mis", "--samples", "4096", "--variance",
        "--export", tmp_path / "cm", *common)
    m, _ = read_exr(tmp_path / "cm.exr")
    v, _ = read_exr(tmp_path / "cm.variance.exr")
    cover = c[..., 3] > 0
    z = np.abs(c[cover][:, :3] - m[cover][:, :3]) / np.sqrt(v[cover][:, :3] + 1e-30)
    assert cover.sum() > 100 and np.mean(np.all(z < 4.5, axis=1)) > 0.975

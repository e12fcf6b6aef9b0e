"""latlong2cube --reconstruction bilinear|box against an independent NumPy model:
box texels are the exact mean of the map taken as piecewise constant; power is
kept; a sharp edge stays sharp; the choice travels in the cube's and every
render's metadata; and the convolution under a box cube agrees with a NumPy sum
over the lat-long texels taken as piecewise constant."""
import math

import numpy as np
import pytest

from conftest import (BLENDER_WORLDS, SOURCE_DIR, cube_solid_angles, face_direction, latlong_solid_angles,
                      read_exr, render, run, strip_faces, write_exr)

SIDE_FACES = (0, 1, 4, 5)


def convert(tmp_path, latlong, name, *args):
    src = tmp_path / f"{name}.in.exr"
    write_exr(src, latlong.astype(np.float32))
    out = tmp_path / f"{name}.exr"
    run("latlong2cube", src, "-o", out, *args)
    return out


# ---- The piecewise-constant map's footprint mean, integrated along meridians ----
#
# Along a meridian phi the footprint is one interval [z_lo, z_hi] of z = cos(theta), and the
# integral of the piecewise-constant map over it is Q_c(z_hi) - Q_c(z_lo), Q_c the column's
# cumulative integral in z (exact, linear within a row). Across meridians: Gauss-Legendre,
# 4 nodes on each of `nodes` equal parts of every span between breaks: column edges, the
# texel's corners, and where an end of the interval crosses a row edge (found by bisection),
# so the integrand is smooth on every span; the test checks convergence by doubling `nodes`.

def column_cumulative(img):
    """Q at every row edge, per column, from the south pole up: (W, H + 1, C), and the edges' z."""
    h = img.shape[0]
    z_edges = np.cos(np.pi * np.arange(h + 1) / h)  # row k spans [z_edges[k+1], z_edges[k]]
    depth = z_edges[:-1] - z_edges[1:]
    below = np.cumsum((img * depth[:, None, None])[::-1], axis=0)[::-1]  # integral from row k's top down
    q = np.concatenate([below, np.zeros((1,) + img.shape[1:])], axis=0)  # q[k] = Q at row edge k
    return np.transpose(q, (1, 0, 2)), z_edges


def q_at(cum, z_edges, column, z):
    """Q_c(z) for arrays of columns and z."""
    h = len(z_edges) - 1
    theta = np.arccos(np.clip(z, -1, 1))
    k = np.clip((theta / np.pi * h).astype(int), 0, h - 1)
    z_top = z_edges[k]
    q_top, q_bottom = cum[column, k], cum[column, k + 1]
    slope = (q_top - q_bottom) / (z_edges[k] - z_edges[k + 1])[:, None]
    return q_top - slope * (z_top - z)[:, None]


def meridian_interval(face, a0, a1, b0, b1, phi):
    """z_lo, z_hi of the texel [a0, a1] x [b0, b1] of `face` along the meridians phi (empty: equal)."""
    if face in SIDE_FACES:
        centre = face_direction(face, np.array(0.0), np.array(0.0))
        phi_face = math.atan2(-float(centre[0]), float(centre[2]))
        a = np.tan(np.angle(np.exp(1j * (phi_face - phi))))  # phi = phi_face - atan(a)
        z = []
        for b in (b0, b1):
            d = np.stack(np.broadcast_arrays(*face_direction(face, a, np.full_like(a, b))), axis=-1)
            z.append(d[:, 1] / np.linalg.norm(d, axis=-1))
        inside = (a >= a0) & (a <= a1)
        return np.where(inside, np.minimum(*z), 0.0), np.where(inside, np.maximum(*z), 0.0)
    # Polar faces: the meridian is the ray a = -rho sin(phi), b = s rho cos(phi), z = s / sqrt(1 + rho^2).
    s = 1.0 if face == 2 else -1.0
    lo, hi = np.zeros_like(phi), np.full_like(phi, np.inf)
    for coef, c0, c1 in ((-np.sin(phi), a0, a1), (s * np.cos(phi), b0, b1)):
        with np.errstate(divide="ignore", invalid="ignore"):
            t0, t1 = c0 / coef, c1 / coef
        flat = np.abs(coef) < 1e-300
        t_lo = np.where(flat, np.where((c0 <= 0) & (c1 >= 0), 0.0, np.inf), np.minimum(t0, t1))
        t_hi = np.where(flat, np.where((c0 <= 0) & (c1 >= 0), np.inf, -np.inf), np.maximum(t0, t1))
        lo, hi = np.maximum(lo, t_lo), np.minimum(hi, t_hi)
    hi = np.maximum(hi, lo)
    z_near, z_far = s / np.sqrt(1 + lo * lo), s / np.sqrt(1 + hi * hi)
    return np.minimum(z_near, z_far), np.maximum(z_near, z_far)


def row_crossings(face, a0, a1, b0, b1, breaks, z_rows, scan=16):
    """The phis between breaks where an end of the meridian interval crosses a row edge:
    brackets from a scan, then bisection to double precision."""
    t = np.linspace(1e-12, 1 - 1e-12, scan + 1)  # not on a break, where the interval may round to empty
    phi = breaks[:-1, None] + np.diff(breaks)[:, None] * t[None, :]
    z = np.stack(meridian_interval(face, a0, a1, b0, b1, phi.ravel())).reshape((2,) + phi.shape)
    side = z[..., None] > z_rows  # (end, span, step, row)
    end, span, step, row = np.nonzero(side[:, :, 1:] != side[:, :, :-1])
    lo, hi = phi[span, step], phi[span, step + 1]
    above = side[end, span, step, row]
    for _ in range(52):
        mid = 0.5 * (lo + hi)
        z_mid = np.stack(meridian_interval(face, a0, a1, b0, b1, mid))[end, np.arange(len(mid))]
        keep_lo = (z_mid > z_rows[row]) == above
        lo, hi = np.where(keep_lo, mid, lo), np.where(keep_lo, hi, mid)
    return 0.5 * (lo + hi)


def footprint_means(img, f, nodes=4):
    """(6, f, f, C): each cube texel's mean of the piecewise-constant map, integrated along meridians."""
    h, w, c = img.shape
    cum, z_edges = column_cumulative(img.astype(np.float64))
    dphi = 2 * np.pi / w
    out = np.zeros((6, f, f, c))
    quadrature_area = np.zeros((6, f, f))
    # `nodes` equal sub-intervals of every span, 4 Gauss-Legendre nodes each.
    x, wx = np.polynomial.legendre.leggauss(4)
    t = ((np.arange(nodes)[:, None] + (x[None, :] + 1) / 2) / nodes).ravel()
    wt = np.tile(wx / 2, nodes) / nodes
    edges = np.arange(f + 1) / f * 2 - 1
    for face in range(6):
        for j in range(f):
            for i in range(f):
                a0, a1, b0, b1 = edges[i], edges[i + 1], edges[j], edges[j + 1]
                corners = [face_direction(face, np.array(a), np.array(b)) for a in (a0, a1) for b in (b0, b1)]
                corner_phi = np.array([math.atan2(-float(d[0]), float(d[2])) for d in corners])
                if face in (2, 3) and a0 <= 0 <= a1 and b0 <= 0 <= b1:
                    start, end = 0.0, 2 * np.pi  # touches the pole: every meridian
                    breaks = [p % (2 * np.pi) for p in corner_phi]
                else:
                    mid = face_direction(face, np.array((a0 + a1) / 2), np.array((b0 + b1) / 2))
                    centre = math.atan2(-float(mid[0]), float(mid[2]))
                    delta = np.angle(np.exp(1j * (corner_phi - centre)))
                    start, end = centre + delta.min(), centre + delta.max()
                    breaks = list(centre + delta)
                breaks += list(np.arange(math.floor(start / dphi) + 1, math.ceil(end / dphi)) * dphi)
                b = np.unique(np.clip(np.array(breaks + [start, end]), start, end))
                b = np.unique(np.concatenate([b, row_crossings(face, a0, a1, b0, b1, b, z_edges[1:-1])]))
                lo, width = b[:-1], np.diff(b)
                phi = (lo[:, None] + width[:, None] * t[None, :]).ravel()
                weight = (width[:, None] * wt[None, :]).ravel()
                z_lo, z_hi = meridian_interval(face, a0, a1, b0, b1, phi)
                column = np.minimum(((phi % (2 * np.pi)) / dphi).astype(int), w - 1)
                power = q_at(cum, z_edges, column, z_hi) - q_at(cum, z_edges, column, z_lo)
                out[face, j, i] = (weight[:, None] * power).sum(axis=0)
                quadrature_area[face, j, i] = (weight * (z_hi - z_lo)).sum()
    exact_area = cube_solid_angles(f)[None]
    # The quadrature's own check: the footprints' areas.
    assert np.max(np.abs(quadrature_area / exact_area - 1)) < 1e-6
    return out / exact_area[..., None]


def cube_power(faces):
    return (faces.astype(np.float64) * cube_solid_angles(faces.shape[1])[None, :, :, None]).sum(axis=(0, 1, 2))


def latlong_power(img):
    h, w = img.shape[:2]
    return (img.astype(np.float64) * latlong_solid_angles(w, h)[:, :, None]).sum(axis=(0, 1))


# The reference converges to double rounding (checked below), so what is left is the cube's
# float32 rounding: 3e-7 of each texel (measured: at most 1.0e-7).
BOX_TOLERANCE = 3e-7


@pytest.mark.parametrize("w,f", [(16, 5), (10, 4), (12, 7), (8, 6)])  # W = 10: no quarter turn is whole columns
def test_box_is_the_exact_piecewise_constant_mean(tmp_path, w, f):
    rng = np.random.default_rng(w * 100 + f)
    img = rng.uniform(0.0, 1.0, (w // 2, w, 3))
    img[rng.integers(0, w // 2), rng.integers(0, w)] = 50.0  # one bright texel: steep steps
    expected = footprint_means(img, f)
    if (w, f) == (16, 5):  # the reference has converged: doubling its nodes moves it by < 1e-10
        assert np.max(np.abs(footprint_means(img, f, nodes=8) / expected - 1)) < 1e-10
    box = strip_faces(read_exr(convert(tmp_path, img, "box", "--face-size", f, "--reconstruction", "box"))[0])
    bilinear = strip_faces(read_exr(convert(tmp_path, img, "bilinear", "--face-size", f))[0])
    err_box = np.max(np.abs(box / expected - 1))
    err_bilinear = np.max(np.abs(bilinear / expected - 1))
    assert err_box < BOX_TOLERANCE, (err_box, err_bilinear)
    assert err_bilinear > 1000 * BOX_TOLERANCE  # the reference tells the two apart


def test_box_keeps_the_power(tmp_path):
    rng = np.random.default_rng(7)
    img = rng.uniform(0.0, 1.0, (32, 64, 3)) ** 4 * 100
    for f in (1, 2, 7, 8, 24, 64):
        faces = strip_faces(read_exr(convert(tmp_path, img, f"p{f}", "--face-size", f, "--reconstruction", "box"))[0])
        assert cube_power(faces) == pytest.approx(latlong_power(img), rel=1e-6), f
    # A constant map gives the constant in every texel.
    flat = strip_faces(read_exr(convert(tmp_path, np.full((32, 64, 3), 3.0), "flat", "--face-size", "7",
                                        "--reconstruction", "box"))[0])
    assert np.max(np.abs(flat / 3.0 - 1)) < BOX_TOLERANCE


def test_box_keeps_the_power_of_real_hdris(tmp_path):
    worlds = sorted(BLENDER_WORLDS.glob("*.exr"))[:2] if BLENDER_WORLDS.exists() else []
    if not worlds:
        worlds = [SOURCE_DIR / "envmaps" / "studio.exr"]
    for world in worlds:
        out = tmp_path / f"{world.stem}.exr"
        run("latlong2cube", world, "-o", out, "--reconstruction", "box", "--face-size", "96", "--sanitize")
        faces = strip_faces(read_exr(out)[0])
        img = np.maximum(read_exr(world)[0][..., :3], 0)  # --sanitize zeroes the negatives
        img = np.where(np.isfinite(img), img, 0)
        assert cube_power(faces) == pytest.approx(latlong_power(img), rel=1e-6), world.name


def texel_sub_directions(f, n):
    """(6, f, f, n*n, 3) directions of an n x n grid over each texel, edges included."""
    edges = np.arange(f + 1) / f * 2 - 1
    t = np.linspace(0, 1, n)
    a = edges[:-1, None] + (edges[1:] - edges[:-1])[:, None] * t[None, :]  # (f, n)
    aa = np.broadcast_to(a[None, :, None, :], (f, f, n, n))  # [j, i, sj, si]: a varies with i
    bb = np.broadcast_to(a[:, None, :, None], (f, f, n, n))
    dirs = np.stack([np.stack(np.broadcast_arrays(*face_direction(k, aa, bb)), axis=-1) for k in range(6)])
    return dirs.reshape(6, f, f, n * n, 3)


def test_a_bright_texel_stays_sharp_under_box(tmp_path):
    # A 1000x texel on a background of 1, on a cube much finer than the map: under box every cube
    # texel wholly inside the bright cell is 1000 and every one wholly outside is 1, to float
    # rounding; only texels the cell's edge crosses are in between. Bilinear spreads it.
    w, h, f = 32, 16, 48
    img = np.ones((h, w, 3))
    ci, cj = 9, 5
    img[cj, ci] = 1000.0
    d = texel_sub_directions(f, 9)
    x = np.arctan2(-d[..., 0], d[..., 2]) % (2 * np.pi) / (2 * np.pi) * w - ci  # in cells from the cell's corner
    y = np.arccos(d[..., 1] / np.linalg.norm(d, axis=-1)) / np.pi * h - cj
    # A margin larger than the sub-samples' spacing (~0.03 cells), so no footprint that reaches
    # into the cell between sub-samples counts as outside, nor one that leaves it as inside.
    m = 0.05
    inside = np.all((x > m) & (x < 1 - m) & (y > m) & (y < 1 - m), axis=-1)
    outside = np.all((x < -m) | (x > 1 + m) | (y < -m) | (y > 1 + m), axis=-1)
    assert inside.sum() > 8 and (~inside & ~outside).sum() > 8
    box = strip_faces(read_exr(convert(tmp_path, img, "box", "--face-size", f, "--reconstruction", "box"))[0])
    bilinear = strip_faces(read_exr(convert(tmp_path, img, "bilinear", "--face-size", f))[0])
    assert np.max(np.abs(box[inside] - 1000.0)) < 1000.0 * 1e-6
    assert np.max(np.abs(box[outside] - 1.0)) < 1e-5
    # Bilinear: texels a whole cube texel away from the cell still see its light, and the cell's
    # inside is not flat.
    assert np.max(bilinear[outside]) > 10.0
    assert np.min(bilinear[inside]) < 900.0


# ---- The choice in the metadata ----

BRDFS = SOURCE_DIR / "brdfs"
CUBE_ATTRS = {"brdfibl:cubeLayout": "strip", "brdfibl:faceOrder": "+X -X +Y -Y +Z -Z"}


def small_map():
    rng = np.random.default_rng(3)
    return rng.uniform(0.1, 1.0, (16, 32, 3))


def render_attrs(tmp_path, name, ibl, *args, mode="uniform"):
    return render(tmp_path, name, "lambert.brdf", "--ibl", ibl, "--resolution", "4", "--mode", mode, "--samples",
                  "1", *args)[1]


def test_the_cube_and_the_render_say_which_reconstruction(tmp_path):
    img = small_map()
    bilinear = convert(tmp_path, img, "bilinear", "--face-size", "8")
    box = convert(tmp_path, img, "box", "--face-size", "8", "--reconstruction", "box")
    assert read_exr(bilinear)[1]["brdfibl:reconstruction"] == "bilinear"
    assert read_exr(box)[1]["brdfibl:reconstruction"] == "box"
    convert(tmp_path, img, "faces_%", "--face-size", "8", "--reconstruction", "box", "--layout", "faces")
    for suffix in ("px", "nx", "py", "ny", "pz", "nz"):
        assert read_exr(tmp_path / f"faces_{suffix}.exr")[1]["brdfibl:reconstruction"] == "box"
    # Renders carry the cube's choice; a lat-long map is converted as latlong2cube's default.
    assert render_attrs(tmp_path, "r_box", box)["brdfibl:reconstruction"] == "box"
    assert render_attrs(tmp_path, "r_faces", tmp_path / "faces_%.exr")["brdfibl:reconstruction"] == "box"
    assert render_attrs(tmp_path, "r_bilinear", bilinear)["brdfibl:reconstruction"] == "bilinear"
    assert render_attrs(tmp_path, "r_latlong", tmp_path / "box.in.exr")["brdfibl:reconstruction"] == "bilinear"
    # A cube written before the attribute existed is bilinear.
    old = tmp_path / "old.exr"
    write_exr(old, read_exr(bilinear)[0], CUBE_ATTRS)
    assert render_attrs(tmp_path, "r_old", old)["brdfibl:reconstruction"] == "bilinear"


def test_envcdf_converts_a_latlong_map_as_asked(tmp_path):
    img = small_map()
    box = convert(tmp_path, img, "box", "--face-size", "8", "--reconstruction", "box")
    latlong = tmp_path / "box.in.exr"
    cdf = tmp_path / "box.envcdf"
    run("envcdf", "build", latlong, "-o", cdf, "--face-size", "8", "--reconstruction", "box")
    # The distribution is the box cube's: brdf-render takes it with that cube and refuses it
    # with the bilinear conversion of the same map.
    assert render_attrs(tmp_path, "ok", box, "--cdf", cdf, mode="env-is")["brdfibl:reconstruction"] == "box"
    out = tmp_path / "refused"
    proc = run("brdf-render", BRDFS / "lambert.brdf", "--quiet", "--ibl", latlong, "--resolution", "4", "--mode",
               "env-is", "--samples", "1", "--cdf", cdf, "--export", out, check=False)
    assert proc.returncode != 0 and not (tmp_path / "refused.exr").exists()
    assert "--reconstruction box" in run("envcdf", "info", cdf).stdout
    # On a cube file the option can only repeat the file's own choice.
    proc = run("envcdf", "build", box, "-o", tmp_path / "x.envcdf", "--reconstruction", "bilinear", check=False)
    assert proc.returncode == 64
    assert proc.stderr.strip() == (f"envcdf: {box}: is a cube of box reconstruction; --reconstruction bilinear "
                                   "only applies to lat-long maps")
    run("envcdf", "build", box, "-o", tmp_path / "y.envcdf", "--reconstruction", "box")


def test_a_cube_with_an_unknown_reconstruction_is_refused(tmp_path):
    img = small_map()
    cube = convert(tmp_path, img, "c", "--face-size", "8")
    bad = tmp_path / "bad.exr"
    write_exr(bad, read_exr(cube)[0], {**CUBE_ATTRS, "brdfibl:reconstruction": "nearest"})
    proc = run("cube2latlong", bad, "-o", tmp_path / "ll.exr", check=False)
    assert proc.returncode == 1 and not (tmp_path / "ll.exr").exists()
    assert proc.stderr.strip() == (f"cube2latlong: {bad}: brdfibl:reconstruction metadata says 'nearest', "
                                   "expected bilinear or box")
    # Faces that disagree are refused too.
    convert(tmp_path, img, "f_%", "--face-size", "8", "--layout", "faces")
    face = tmp_path / "f_pz.exr"
    pixels, attrs = read_exr(face)
    kept = {k: v for k, v in attrs.items() if k.startswith("brdfibl:")}
    write_exr(face, pixels, {**kept, "brdfibl:reconstruction": "box"})
    proc = run("cube2latlong", tmp_path / "f_%.exr", "-o", tmp_path / "ll2.exr", check=False)
    assert proc.returncode == 1
    assert "f_pz.exr: brdfibl:reconstruction metadata says box, the +X face's says bilinear" in proc.stderr
    proc = run("latlong2cube", tmp_path / "c.in.exr", "-o", tmp_path / "z.exr", "--reconstruction", "nearest",
               check=False)
    assert proc.returncode == 64 and not (tmp_path / "z.exr").exists()


# ---- The measurement: GGX alpha 0.01 under Blender's sunset ----

def ggx_cosine_weighted(L, N, V, alpha, f0=0.04):
    """f_r(L, V) max(N.L, 0) of brdfs/ggx.brdf (isotropic, tint 1), written again; L (..., 3) unit."""
    lz, vz = L @ N, float(V @ N)
    hv = L + V
    hv = hv / np.linalg.norm(hv, axis=-1, keepdims=True)
    hz = hv @ N
    a2 = alpha * alpha
    d = (1 - hz * hz) / a2 + hz * hz
    ndf = 1 / (np.pi * a2 * d * d)

    def smith_lambda(wz):
        wz = np.maximum(wz, 1e-12)
        return 0.5 * (np.sqrt(1 + a2 * (1 - wz * wz) / (wz * wz)) - 1)

    g = 1 / (1 + smith_lambda(lz) + smith_lambda(vz))
    fresnel = f0 + (1 - f0) * (1 - np.clip(hv @ V, 0, 1)) ** 5
    return np.where(lz > 0, ndf * g * fresnel / (4 * vz), 0.0)  # f_r lz: the 1 / lz cancels


def subcells(w, h, ci, cj, n):
    """Directions (m, n*n, 3) and solid angles (m,) of n x n equal-area sub-cells of cells (ci, cj)."""
    t = (np.arange(n) + 0.5) / n
    phi = (ci[:, None] + t[None, :]) * (2 * np.pi / w)
    z_top, z_bottom = np.cos(np.pi * cj / h), np.cos(np.pi * (cj + 1) / h)
    z = z_top[:, None] - (z_top - z_bottom)[:, None] * t[None, :]
    phi, z = np.broadcast_arrays(phi[:, None, :], z[:, :, None])
    s = np.sqrt(np.maximum(0, 1 - z * z))
    d = np.stack([-s * np.sin(phi), z, s * np.cos(phi)], axis=-1).reshape(len(ci), n * n, 3)
    return d, (2 * np.pi / w) * (z_top - z_bottom) / (n * n)


def piecewise_constant_ggx(img, N, alpha, levels=(32, 8, 1)):
    """Outgoing radiance toward +Z of the lat-long map taken as piecewise constant: the sum over
    its texels of each texel's radiance times the lobe's integral over the texel's exact cell,
    with 32 x 32 sub-cells within 0.1 rad of the mirror direction, 8 x 8 within 0.3, the centre
    elsewhere (64, 16, 4 moves it by < 1e-4 at the pixels below)."""
    h, w = img.shape[:2]
    V = np.array([0.0, 0.0, 1.0])
    R = 2 * (N @ V) * N - V
    cj, ci = np.meshgrid(np.arange(h), np.arange(w), indexing="ij")
    ci, cj = ci.ravel(), cj.ravel()
    centre, _ = subcells(w, h, ci, cj, 1)
    angle = np.arccos(np.clip(centre[:, 0] @ R, -1, 1))
    total = np.zeros(3)
    fine, middle, far = levels
    for n, sel in ((fine, angle < 0.1), (middle, (angle >= 0.1) & (angle < 0.3)), (far, angle >= 0.3)):
        d, area = subcells(w, h, ci[sel], cj[sel], n)
        lobe = ggx_cosine_weighted(d, N, V, alpha).sum(axis=1) * area
        total += (img[cj[sel], ci[sel]] * lobe[:, None]).sum(axis=0)
    return total


def luminance(rgb):
    return rgb[..., 0] * 0.2126 + rgb[..., 1] * 0.7152 + rgb[..., 2] * 0.0722


def around(R, radius, count=24):
    """count directions at `radius` radians from R, and R."""
    t = np.cross(R, [0.0, 1.0, 0.0] if abs(R[1]) < 0.9 else [1.0, 0.0, 0.0])
    t /= np.linalg.norm(t)
    b = np.cross(R, t)
    a = np.arange(count) * 2 * np.pi / count
    ring = np.cos(radius) * R + np.sin(radius) * (np.cos(a)[:, None] * t + np.sin(a)[:, None] * b)
    return np.vstack([R, ring])


def lookup(img, d):
    h, w = img.shape[:2]
    i = np.minimum((np.arctan2(-d[:, 0], d[:, 2]) % (2 * np.pi) / (2 * np.pi) * w).astype(int), w - 1)
    j = np.minimum((np.arccos(np.clip(d[:, 1], -1, 1)) / np.pi * h).astype(int), h - 1)
    return img[j, i]


def sunset_map(width=256):
    """Blender's sunset, reduced to width x width/2 by exact cell means (k x k source texels each,
    weighted by solid angle), negatives zeroed: the small real map of the measurement."""
    src = BLENDER_WORLDS / "sunset.exr"
    if not src.exists():
        pytest.skip("blender-data is not installed (scripts/install-deps.sh installs it)")
    img = np.maximum(read_exr(src)[0][..., :3].astype(np.float64), 0)
    h, w = img.shape[:2]
    k = w // width
    row_weight = latlong_solid_angles(w, h)[:, 0]
    power = (img * row_weight[:, None, None]).reshape(h // k, k, w // k, k, 3).sum(axis=(1, 3))
    return power / (k * row_weight.reshape(h // k, k).sum(axis=1))[:, None, None]


def test_measurement_ggx_001_under_sunset_agrees_with_the_piecewise_constant_map(tmp_path):
    # Issue 18, item 7, at a CI size: Blender's sunset reduced to 256 x 128, cubes of face 176
    # (twice the default: texels of at most 0.65 degrees, against a lobe ~1.5 degrees wide),
    # GGX alpha 0.01 by the convolution, 16 x 16 pixels, against the NumPy sum over the map's
    # texels as piecewise constant. Pixels that reflect a sharp edge: luminance within 0.02 rad of
    # the mirror direction spans more than 4x; smooth ones: less than 1.1x within 0.06 rad.
    # Measured (bilinear -> box): edge max 7.4% -> 2.3%, median 3.5% -> 0.7%; smooth max 0.08% -> 0.03%.
    img = sunset_map(256)
    src = tmp_path / "sunset256.exr"
    write_exr(src, img.astype(np.float32))
    res, alpha = 16, 0.01
    x = ((np.arange(res) + 0.5) / res * 2 - 1) * 1.1
    xx, yy = np.meshgrid(x, -x)
    normals = np.stack([xx, yy, np.sqrt(np.maximum(0, 1 - xx * xx - yy * yy))], axis=-1)
    V = np.array([0.0, 0.0, 1.0])
    edge, smooth = [], []
    for j, i in zip(*np.nonzero((xx * xx + yy * yy < 1) & (normals[..., 2] > 0.3))):
        N = normals[j, i]
        R = 2 * N[2] * N - V
        near, wide = luminance(lookup(img, around(R, 0.02))), luminance(lookup(img, around(R, 0.06)))
        if near.max() > 4 * near.min():
            edge.append((j, i))
        elif wide.max() < 1.1 * wide.min():
            smooth.append((j, i))
    assert len(edge) >= 6 and len(smooth) >= 10
    reference = {p: piecewise_constant_ggx(img, normals[p], alpha) for p in edge + smooth}
    errors = {}
    for rec in ("bilinear", "box"):
        cube = tmp_path / f"{rec}.exr"
        run("latlong2cube", src, "-o", cube, "--face-size", "176", "--reconstruction", rec)
        out = tmp_path / f"render_{rec}"
        run("brdf-render", BRDFS / "ggx.brdf", "--quiet", "--ibl", cube, "--resolution", res, "--mode",
            "convolution", "--param", f"alpha={alpha}", "--export", out)
        image, attrs = read_exr(f"{out}.exr")
        assert attrs["brdfibl:reconstruction"] == rec
        errors[rec] = {kind: np.array([np.max(np.abs(image[p][:3] / reference[p] - 1)) for p in pixels])
                       for kind, pixels in (("edge", edge), ("smooth", smooth))}
    print({rec: {kind: (float(e.max()), float(np.median(e))) for kind, e in kinds.items()}
           for rec, kinds in errors.items()})
    box, bilinear = errors["box"], errors["bilinear"]
    assert box["edge"].max() < 0.035 and np.median(box["edge"]) < 0.012
    assert box["edge"].max() < bilinear["edge"].max() / 2.5
    assert np.median(box["edge"]) < np.median(bilinear["edge"]) / 3
    assert box["smooth"].max() < 0.001 and bilinear["smooth"].max() < 0.002

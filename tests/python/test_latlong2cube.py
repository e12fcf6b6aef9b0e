"""latlong2cube and cube2latlong against an independent numpy model of the conventions."""
import numpy as np
import pytest

from conftest import (FACE_NAMES, SOURCE_DIR, cube_directions, cube_solid_angles, direction_to_latlong_pixel,
                      latlong_directions, latlong_solid_angles, read_exr, run, strip_faces, write_exr)


def to_cube(tmp_path, latlong, *args, name="cube.exr"):
    src = tmp_path / "in.exr"
    write_exr(src, latlong)
    out = tmp_path / name
    run("latlong2cube", src, "-o", out, *args)
    return out


def cube_energy(faces):
    f = faces.shape[1]
    return (faces * cube_solid_angles(f)[None, :, :, None]).sum(axis=(0, 1, 2))


def latlong_energy(img):
    h, w = img.shape[:2]
    return (img * latlong_solid_angles(w, h)[:, :, None]).sum(axis=(0, 1))


def test_default_face_size_rule(tmp_path):
    # Smallest multiple of 8 >= W / pi.
    for w, expected in [(512, 168), (1024, 328), (64, 24)]:
        out = to_cube(tmp_path, np.ones((w // 2, w, 3)), name=f"c{w}.exr")
        pixels, attrs = read_exr(out)
        assert pixels.shape[:2] == (expected, 6 * expected)
        assert attrs["brdfibl:cubeLayout"] == "strip"
        assert attrs["brdfibl:faceOrder"] == "+X -X +Y -Y +Z -Z"


@pytest.mark.parametrize("face", range(6))
def test_single_bright_texel_lands_in_nearest_cube_texel(tmp_path, face):
    w, h, f = 1024, 512, 12
    centres = cube_directions(f)
    rng = np.random.default_rng(face)
    for trial in range(3):
        j, i = rng.integers(0, f, size=2)
        d = centres[face, j, i]
        pi, pj = direction_to_latlong_pixel(d, w, h)
        img = np.zeros((h, w, 3), np.float32)
        img[pj, pi] = 1000.0
        faces = strip_faces(read_exr(to_cube(tmp_path, img, "--face-size", f, name=f"c{trial}.exr"))[0])
        k, jj, ii = np.unravel_index(np.argmax(faces[..., 0]), faces.shape[:3])
        # The brightest cube texel is the one whose centre direction is nearest to the source texel's.
        src_dir = latlong_directions(w, h)[pj, pi]
        nearest = np.unravel_index(np.argmax(centres @ src_dir), centres.shape[:3])
        assert (k, jj, ii) == nearest == (face, j, i)
        # ...and the texel's energy is kept (exact footprint integration).
        e_src = 1000.0 * latlong_solid_angles(w, h)[pj, 0]
        assert cube_energy(faces)[0] == pytest.approx(e_src, rel=1e-3)


def test_orientation_map_faces(tmp_path):
    """Each face of the orientation map's cube is its axis colour, in every layout."""
    src = SOURCE_DIR / "envmaps" / "orientation.exr"
    colours = np.array([[1, 0, 0], [0, 1, 1], [0, 1, 0], [1, 0, 1], [0, 0, 1], [1, 1, 0]], np.float32)
    out = tmp_path / "strip.exr"
    run("latlong2cube", src, "-o", out, "--face-size", 32)
    faces = strip_faces(read_exr(out)[0])
    inner = faces[:, 4:-4, 4:-4]  # away from the face edges, where colours blend
    for k in range(6):
        assert np.abs(inner[k] - colours[k]).max() < 1e-3, FACE_NAMES[k]


def test_layout_placement(tmp_path):
    """hcross, vcross and faces hold the same faces as the strip, at the documented places."""
    src = SOURCE_DIR / "envmaps" / "studio.exr"
    f = 16
    run("latlong2cube", src, "-o", tmp_path / "s.exr", "--face-size", f)
    faces = strip_faces(read_exr(tmp_path / "s.exr")[0])
    run("latlong2cube", src, "-o", tmp_path / "h.exr", "--face-size", f, "--layout", "hcross")
    run("latlong2cube", src, "-o", tmp_path / "v.exr", "--face-size", f, "--layout", "vcross")
    run("latlong2cube", src, "-o", tmp_path / "f_%.exr", "--face-size", f, "--layout", "faces")
    h, hattrs = read_exr(tmp_path / "h.exr")
    v, vattrs = read_exr(tmp_path / "v.exr")
    assert h.shape[:2] == (3 * f, 4 * f) and hattrs["brdfibl:cubeLayout"] == "hcross"
    assert v.shape[:2] == (4 * f, 3 * f) and vattrs["brdfibl:cubeLayout"] == "vcross"
    cell = lambda img, c, r: img[r * f:(r + 1) * f, c * f:(c + 1) * f]
    # hcross: row 1 = -X +Z +X -Z, +Y above +Z, -Y below.
    for k, (c, r) in enumerate([(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)]):
        np.testing.assert_array_equal(cell(h, c, r), faces[k])
        if k < 5:
            np.testing.assert_array_equal(cell(v, c, r), faces[k])
    # vcross: -Z under -Y, turned by 180 degrees.
    np.testing.assert_array_equal(cell(v, 1, 3), faces[5][::-1, ::-1])
    assert np.all(cell(h, 0, 0) == 0) and np.all(cell(v, 0, 3) == 0)
    for k, suffix in enumerate(["px", "nx", "py", "ny", "pz", "nz"]):
        img, attrs = read_exr(tmp_path / f"f_{suffix}.exr")
        np.testing.assert_array_equal(img, faces[k])
        assert attrs["brdfibl:cubeLayout"] == "faces" and attrs["brdfibl:face"] == FACE_NAMES[k]
    # Every layout converts back to the same lat-long map.
    backs = []
    for name in ["s.exr", "h.exr", "v.exr", "f_%.exr"]:
        run("cube2latlong", tmp_path / name, "-o", tmp_path / f"back-{name.replace('%', 'x')}", "--width", 128)
        backs.append(read_exr(tmp_path / f"back-{name.replace('%', 'x')}")[0])
    for b in backs[1:]:
        np.testing.assert_array_equal(b, backs[0])


@pytest.mark.parametrize("name", ["furnace", "sky-sun", "studio", "orientation", "single-texel"])
def test_energy_preserved_on_synthetic_maps(tmp_path, name):
    src = SOURCE_DIR / "envmaps" / f"{name}.exr"
    img = read_exr(src)[0]
    run("latlong2cube", src, "-o", tmp_path / "c.exr")
    faces = strip_faces(read_exr(tmp_path / "c.exr")[0])
    # Even a 1-degree sun or a single texel keeps its energy (the issue asks 0.2%).
    np.testing.assert_allclose(cube_energy(faces), latlong_energy(img), rtol=1e-4)
    # Means of a non-negative reconstruction: never negative, never above the source's maximum.
    assert faces.min() >= 0.0 and faces.max() <= img.max() * (1 + 1e-6)
    if name == "furnace":
        np.testing.assert_allclose(faces, 1.0, rtol=1e-6)


def test_energy_preserved_on_real_hdris(tmp_path, blender_worlds):
    for src in blender_worlds:
        img = read_exr(src)[0]
        img = np.where(np.isfinite(img) & (img > 0), img, 0)  # what --sanitize does
        out = tmp_path / f"{src.stem}.exr"
        run("latlong2cube", src, "-o", out, "--sanitize")
        faces = strip_faces(read_exr(out)[0])
        # The issue asks 0.2%; one phi node per span of the polar faces gives up to 2e-4 (interior.exr).
        np.testing.assert_allclose(cube_energy(faces), latlong_energy(img), rtol=1e-3, err_msg=src.name)
        assert faces.min() >= 0.0 and faces.max() <= img.max() * (1 + 1e-6), src.name


def smooth_map(w, h):
    """A smooth function of direction (low-order polynomial), positive."""
    d = latlong_directions(w, h)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    return np.stack([1.5 + 0.5 * x + 0.3 * y * z, 1.2 + 0.4 * y - 0.2 * x * x, 1.0 + 0.3 * z + 0.2 * x * y], -1)


def test_round_trip_smooth_map(tmp_path):
    """lat-long -> cube -> lat-long on a smooth map: relative RMS error below 1e-3, max below 1e-2."""
    w, h = 512, 256
    img = smooth_map(w, h).astype(np.float32)
    cube = to_cube(tmp_path, img)
    run("cube2latlong", cube, "-o", tmp_path / "back.exr", "--width", w)
    back, attrs = read_exr(tmp_path / "back.exr")
    assert back.shape == img.shape
    rel = (back - img) / img
    assert np.sqrt(np.mean(rel ** 2)) < 1e-3
    assert np.abs(rel).max() < 1e-2


def test_downsampling_checkerboard_keeps_region_means(tmp_path):
    """A 1-texel checkerboard of 0 and 2 seen through a coarse cube averages to 1: no aliasing."""
    w, h = 2048, 1024
    jj, ii = np.mgrid[0:h, 0:w]
    img = np.repeat((((ii + jj) % 2) * 2.0)[:, :, None], 3, axis=2).astype(np.float32)
    faces = strip_faces(read_exr(to_cube(tmp_path, img, "--face-size", 24))[0])
    # Away from the poles (where lat-long texels shrink in phi) every cube texel is the mean.
    dirs = cube_directions(24)
    band = np.abs(dirs[..., 1]) < 0.8
    assert np.abs(faces[band] - 1.0).max() < 0.02


def test_upsampling_is_at_least_bilinear(tmp_path):
    """A cube finer than its source: values between two source texels are interpolated."""
    w, h = 64, 32
    img = np.zeros((h, w, 3), np.float32)
    img[:, w // 2:] = 1.0  # a step at u = 0.5 (toward -Z) and at the seam
    faces = strip_faces(read_exr(to_cube(tmp_path, img, "--face-size", 64))[0])
    values = np.unique(np.round(faces[5, 32, :, 0], 4))
    assert len(values) > 4  # intermediate values across the step, not a hard edge


# ---- bad input ----

def assert_fails_cleanly(tmp_path, proc, out, *needles):
    assert proc.returncode != 0
    line = proc.stderr.strip()
    assert "\n" not in line and line.startswith(("latlong2cube: ", "cube2latlong: "))
    for n in needles:
        assert n in line, line
    assert not out.exists()
    assert not [p for p in out.parent.iterdir() if ".tmp-" in p.name]


def test_bad_inputs(tmp_path):
    out = tmp_path / "out.exr"
    p = run("latlong2cube", tmp_path / "missing.exr", "-o", out, check=False)
    assert_fails_cleanly(tmp_path, p, out, "missing.exr", "no such file")
    junk = tmp_path / "junk.exr"
    junk.write_bytes(b"this is not an image at all" * 10)
    p = run("latlong2cube", junk, "-o", out, check=False)
    assert_fails_cleanly(tmp_path, p, out, "junk.exr")
    write_exr(tmp_path / "square.exr", np.ones((64, 64, 3)))
    p = run("latlong2cube", tmp_path / "square.exr", "-o", out, check=False)
    assert_fails_cleanly(tmp_path, p, out, "square.exr", "64x64", "twice as wide")
    bad = np.ones((32, 64, 3), np.float32)
    bad[3, 7, 1] = np.nan
    bad[5, 2, 0] = np.inf
    bad[9, 9, 2] = -1
    write_exr(tmp_path / "nan.exr", bad)
    p = run("latlong2cube", tmp_path / "nan.exr", "-o", out, check=False)
    assert_fails_cleanly(tmp_path, p, out, "nan.exr", "3 channel values", "pixel 7,3", "--sanitize")
    p = run("latlong2cube", tmp_path / "nan.exr", "-o", out, "--sanitize")
    assert "set 3" in p.stderr
    faces = strip_faces(read_exr(out)[0])
    assert np.all(np.isfinite(faces)) and faces.min() >= 0
    out.unlink()
    p = run("latlong2cube", tmp_path / "square.exr", "-o", out, "--layout", "diagonal", check=False)
    assert p.returncode == 64 and "diagonal" in p.stderr
    p = run("latlong2cube", tmp_path / "nan.exr", "-o", out, "--layout", "faces", check=False)
    assert p.returncode == 64 and "%" in p.stderr
    p = run("latlong2cube", tmp_path / "nan.exr", "-o", tmp_path / "no-such-dir" / "c.exr", "--sanitize", check=False)
    assert p.returncode == 1 and "no-such-dir" in p.stderr
    # A cube is not a lat-long map, and a lat-long map (no layout metadata) is not a cube.
    run("latlong2cube", SOURCE_DIR / "envmaps" / "furnace.exr", "-o", tmp_path / "cube.exr")
    p = run("latlong2cube", tmp_path / "cube.exr", "-o", out, check=False)
    assert_fails_cleanly(tmp_path, p, out, "cube.exr", "is a cube map")
    p = run("cube2latlong", SOURCE_DIR / "envmaps" / "furnace.exr", "-o", out, check=False)
    assert_fails_cleanly(tmp_path, p, out, "furnace.exr", "not a cube file", "brdfibl:cubeLayout")
    write_exr(tmp_path / "wrong-order.exr", np.ones((8, 48, 3)),
              {"brdfibl:cubeLayout": "strip", "brdfibl:faceOrder": "+X +Y +Z -X -Y -Z"})
    p = run("cube2latlong", tmp_path / "wrong-order.exr", "-o", out, check=False)
    assert_fails_cleanly(tmp_path, p, out, "wrong-order.exr", "face order")
    write_exr(tmp_path / "wrong-size.exr", np.ones((8, 40, 3)),
              {"brdfibl:cubeLayout": "strip", "brdfibl:faceOrder": "+X -X +Y -Y +Z -Z"})
    p = run("cube2latlong", tmp_path / "wrong-size.exr", "-o", out, check=False)
    assert_fails_cleanly(tmp_path, p, out, "wrong-size.exr", "does not fit")
    p = run("cube2latlong", tmp_path / "missing_%.exr", "-o", out, check=False)
    assert_fails_cleanly(tmp_path, p, out, "missing_px.exr", "no such file")
    p = run("cube2latlong", tmp_path / "cube.exr", "-o", out, "--width", 33, check=False)
    assert p.returncode == 64 and "even" in p.stderr


def test_help_and_version():
    for name, option in [("latlong2cube", "--face-size"), ("cube2latlong", "--width"), ("envmap-gen", "--all"),
                         ("imgdiff", "--metric"), ("gl-info", "--json")]:
        assert option in run(name, "--help").stdout, name
        v = run(name, "--version")
        assert name in v.stdout and "brdf-ibl" in v.stdout


def write_pfm(path, img):
    """Portable float map, written here from the format's definition: bottom row first."""
    h, w, _ = img.shape
    with open(path, "wb") as f:
        f.write(f"PF\n{w} {h}\n-1.0\n".encode())
        f.write(np.ascontiguousarray(img[::-1], dtype="<f4").tobytes())


@pytest.mark.parametrize("ext", ["hdr", "pfm"])
def test_reads_radiance_hdr_and_pfm(tmp_path, ext):
    """Other formats come through the OpenImageIO plug-in and give the same cube as EXR."""
    import OpenImageIO as oiio
    img = smooth_map(128, 64).astype(np.float32)
    write_exr(tmp_path / "in.exr", img)
    if ext == "pfm":
        write_pfm(tmp_path / "in.pfm", img)
        stored = img
    else:
        assert oiio.ImageBuf(str(tmp_path / "in.exr")).write(str(tmp_path / "in.hdr")), oiio.geterror()
        stored = oiio.ImageBuf(str(tmp_path / "in.hdr")).get_pixels(oiio.FLOAT)  # as the file holds it
        # RGBE: 8 bits of mantissa under an exponent shared by the pixel's channels.
        assert np.all(np.abs(stored - img) <= img.max(axis=-1, keepdims=True) / 128)
    write_exr(tmp_path / "stored.exr", stored)
    run("latlong2cube", tmp_path / f"in.{ext}", "-o", tmp_path / "a.exr")
    run("latlong2cube", tmp_path / "stored.exr", "-o", tmp_path / "b.exr")
    np.testing.assert_array_equal(read_exr(tmp_path / "a.exr")[0], read_exr(tmp_path / "b.exr")[0])


def test_shipped_envmaps_match_their_generator(tmp_path):
    run("envmap-gen", "--all", "-o", tmp_path)
    for src in sorted((SOURCE_DIR / "envmaps").glob("*.exr")):
        np.testing.assert_array_equal(read_exr(tmp_path / src.name)[0], read_exr(src)[0], err_msg=src.name)


def test_stiff_synthetic_maps(tmp_path):
    run("envmap-gen", "sun-1e8", "black", "--width", "512", "-o", tmp_path)
    black, _ = read_exr(tmp_path / "black.exr")
    assert black.shape == (256, 512, 3) and not black.any()
    sun, _ = read_exr(tmp_path / "sun-1e8.exr")
    h, w = sun.shape[:2]
    theta = (np.arange(h) + 0.5) / h * np.pi
    texel = np.broadcast_to((2 * np.pi / w) * (np.pi / h) * np.sin(theta)[:, None], (h, w))  # solid angle
    hot = sun[..., 0] > 1e3
    assert 0 < hot.sum() < 20
    # The sun's power: 1e8 over a 0.5-degree cap (the sky under it is at most 1).
    power = np.sum(sun[..., 0][hot] * texel[hot])
    assert power == pytest.approx(1e8 * 2 * np.pi * (1 - np.cos(np.radians(0.5))), rel=0.02)
    assert sun[..., 0][~hot].max() <= 1.0


def test_half_output_is_half_and_refuses_values_beyond_its_range(tmp_path):
    import OpenImageIO as oiio
    run("latlong2cube", SOURCE_DIR / "envmaps" / "studio.exr", "--half", "-o", tmp_path / "h.exr")
    run("latlong2cube", SOURCE_DIR / "envmaps" / "studio.exr", "-o", tmp_path / "f.exr")
    spec = oiio.ImageInput.open(str(tmp_path / "h.exr")).spec()
    assert spec.format == oiio.HALF
    h, _ = read_exr(tmp_path / "h.exr")
    f, _ = read_exr(tmp_path / "f.exr")
    np.testing.assert_array_equal(h, f.astype(np.float16).astype(np.float32))
    run("cube2latlong", tmp_path / "h.exr", "--half", "-o", tmp_path / "back.exr")
    assert oiio.ImageInput.open(str(tmp_path / "back.exr")).spec().format == oiio.HALF
    # A sun of 1e8 would become Inf in half: refused, one line, no file.
    run("envmap-gen", "sun-1e8", "--width", "64", "-o", tmp_path / "sun.exr")
    proc = run("latlong2cube", tmp_path / "sun.exr", "--half", "-o", tmp_path / "sunh.exr", check=False)
    assert proc.returncode != 0 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
    assert "half" in proc.stderr and not (tmp_path / "sunh.exr").exists()

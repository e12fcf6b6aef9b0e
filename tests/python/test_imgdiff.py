"""imgdiff end to end: exit codes, report formats, diff images, masks, and
agreement with two independent tools.

What the other tools compute (checked on OpenImageIO 2.4 and ImageMagick
6.9.11 Q16 HDRI, see the cross-check tests below):
- OpenImageIO's idiff (ImageBufAlgo::compare): every channel counts, alpha
  included, and a channel missing in one image compares as 0. "Mean error" is
  mean |a - b| and "RMS error" sqrt(mean (a - b)^2) over pixels x channels;
  "Peak SNR" is 20 log10(peak / RMS) with peak = max(1, the largest value of
  either image); "Max error" is the first largest |a - b| in scan order, with
  its (x, y, channel). All printed with 6 significant digits.
- ImageMagick's `compare -metric MSE` prints "absolute (normalised)": pixels are
  held as value * QuantumRange (65535, floats in the HDRI build, so values
  outside [0, 1] survive), the normalised figure is mean over pixels and the
  R, G, B channels of (QuantumScale * (p - q))^2, i.e. plain MSE in [0, 1]
  units, and the absolute one is that times QuantumRange. For RGB the mean
  runs over the three channels; the alpha channel is not one of the averaged
  channels (a pure alpha difference gives 0), but transparent pixels do not
  compare their stored colour, so the tests use RGB images only. `-precision
  15` prints 15 digits; what limits agreement is the 32-bit float quantum.
  Debian's build here has no EXR coder (libmagickcore-6.q16hdri-6-extra), so
  the images it reads are 32-bit float TIFFs.
"""

import csv
import io
import json
import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import OpenImageIO as oiio
import pytest

from conftest import scaled

BIN_DIR = os.environ.get("BRDFIBL_BIN_DIR")
if not BIN_DIR:
    pytest.skip("BRDFIBL_BIN_DIR is not set (run through ctest)", allow_module_level=True)
IMGDIFF = str(Path(BIN_DIR) / "imgdiff")
IM_COMPARE = shutil.which("compare-im6.q16hdri")
IDIFF = shutil.which("idiff")
STUDIO_LIGHTS = Path("/usr/share/blender/datafiles/studiolights/world")


def write(path, pixels, fmt=oiio.FLOAT, channelnames=None):
    pixels = np.ascontiguousarray(pixels, dtype=np.float32)
    if pixels.ndim == 2:
        pixels = pixels[:, :, None]
    h, w, c = pixels.shape
    spec = oiio.ImageSpec(w, h, c, fmt)
    if channelnames:
        spec.channelnames = channelnames
    out = oiio.ImageOutput.create(str(path))
    assert out, oiio.geterror()
    assert out.open(str(path), spec), out.geterror()
    assert out.write_image(pixels), out.geterror()
    out.close()
    return path


def read(path):
    inp = oiio.ImageInput.open(str(path))
    assert inp, oiio.geterror()
    spec = inp.spec()
    pixels = inp.read_image(oiio.FLOAT)
    meta = {a.name: a.value for a in spec.extra_attribs}
    names = list(spec.channelnames)
    inp.close()
    return pixels, names, meta


def imgdiff(*args):
    return subprocess.run([IMGDIFF, *map(str, args)], capture_output=True, text=True, timeout=scaled(120))


def as_f64(a):
    return np.asarray(a, dtype=np.float32).astype(np.float64)


def expected_metrics(test, ref):
    """CONVENTIONS' metrics over pixels and R, G, B, in double."""
    x, y = as_f64(test)[..., :3], as_f64(ref)[..., :3]
    d = x - y
    mse = np.mean(d * d)
    return {
        "mse": mse,
        "rmse": math.sqrt(mse),
        "mae": np.mean(np.abs(d)),
        "relmse": np.mean(d * d / (y * y + 0.01)),
        "psnr": 10 * math.log10(y.max() ** 2 / mse),
        "max": np.abs(d).max(),
    }


@pytest.fixture
def pair(tmp_path):
    """Two random 3-channel 8 x 6 images in [0, 1], and their files."""
    rng = np.random.default_rng(7)
    test = rng.random((6, 8, 3)).astype(np.float32)
    ref = rng.random((6, 8, 3)).astype(np.float32)
    return test, ref, write(tmp_path / "test.exr", test), write(tmp_path / "ref.exr", ref)


def report(*args):
    r = imgdiff(*args, "--json")
    assert r.returncode in (0, 1, 2), r.stderr
    return json.loads(r.stdout), r.returncode


# --- exit codes -------------------------------------------------------------


def test_exit_0_pass_for_identical_images(pair):
    _, _, _, ref = pair
    r = imgdiff(ref, ref, "--fail", "0")
    assert r.returncode == 0, r.stderr
    assert re.search(r"^verdict\s+PASS$", r.stdout, re.M)
    assert re.search(r"^mse\s+0\b", r.stdout, re.M)


def test_exit_1_warn_and_2_fail_on_mse(pair):
    test, ref, tf, rf = pair
    mse = expected_metrics(test, ref)["mse"]
    assert imgdiff(tf, rf).returncode == 0  # no threshold: report only
    r = imgdiff(tf, rf, "--warn", mse / 2, "--fail", mse * 2)
    assert r.returncode == 1 and re.search(r"^verdict\s+WARN", r.stdout, re.M)
    r = imgdiff(tf, rf, "--warn", mse / 4, "--fail", mse / 2)
    assert r.returncode == 2 and re.search(r"^verdict\s+FAIL", r.stdout, re.M)
    assert imgdiff(tf, rf, "--fail", mse * 1.000001).returncode == 0


def test_psnr_thresholds_run_the_other_way(pair):
    test, ref, tf, rf = pair
    psnr = expected_metrics(test, ref)["psnr"]
    assert imgdiff(tf, rf, "--metric", "psnr", "--warn", psnr - 1, "--fail", psnr - 2).returncode == 0
    assert imgdiff(tf, rf, "--metric", "psnr", "--warn", psnr + 1, "--fail", psnr - 2).returncode == 1
    assert imgdiff(tf, rf, "--metric", "psnr", "--warn", psnr + 2, "--fail", psnr + 1).returncode == 2
    # A warn threshold worse than the fail threshold is a usage error.
    assert imgdiff(tf, rf, "--metric", "psnr", "--warn", 10, "--fail", 20).returncode == 64


def test_exit_3_size_mismatch(tmp_path, pair):
    _, _, tf, _ = pair
    other = write(tmp_path / "other.exr", np.zeros((6, 7, 3)))
    r = imgdiff(tf, other)
    assert r.returncode == 3
    assert r.stderr.startswith(f"imgdiff: {tf}: size mismatch")
    assert r.stdout == ""


def test_exit_3_channels_that_cannot_be_compared(tmp_path, pair):
    _, _, tf, _ = pair
    grey = write(tmp_path / "grey.exr", np.zeros((6, 8, 1)))
    assert imgdiff(tf, grey).returncode == 3


def test_exit_4_missing_file(tmp_path, pair):
    _, _, tf, _ = pair
    missing = tmp_path / "missing.exr"
    r = imgdiff(tf, missing)
    assert r.returncode == 4
    assert r.stderr == f"imgdiff: {missing}: no such file\n"
    assert imgdiff(missing, tf).returncode == 4


def test_exit_4_not_an_image(tmp_path, pair):
    _, _, tf, _ = pair
    for name in ("notes.txt", "fake.exr"):
        bogus = tmp_path / name
        bogus.write_text("this is not an image\n")
        r = imgdiff(bogus, tf)
        assert r.returncode == 4, (name, r.stderr)
        assert r.stderr.startswith(f"imgdiff: {bogus}: ")


def test_exit_64_bad_command_line(pair):
    _, _, tf, rf = pair
    for args in (
        [tf, rf, "--metric", "ssim"],
        [tf],
        [tf, rf, "--json", "--csv"],
        [tf, rf, "--peak", "0"],
        [tf, rf, "--mask", "luma"],
        [tf, rf, "--warn", "0.2", "--fail", "0.1"],
        [tf, rf, "--diff-image", "out.tif"],
    ):
        r = imgdiff(*args)
        assert r.returncode == 64, (args, r.stderr)
        assert r.stderr.startswith("imgdiff: ")


def test_exit_4_when_the_diff_image_cannot_be_written(tmp_path, pair):
    _, _, tf, rf = pair
    r = imgdiff(tf, rf, "--diff-image", tmp_path / "no" / "such" / "folder" / "d.exr")
    assert r.returncode == 4, r.stderr


# --- reports ----------------------------------------------------------------


def test_json_values(pair):
    test, ref, tf, rf = pair
    rep, code = report(tf, rf)
    assert code == 0
    want = expected_metrics(test, ref)
    for key in ("mse", "rmse", "mae", "relmse", "psnr"):
        assert rep["overall"][key] == pytest.approx(want[key], rel=1e-8), key
    assert rep["overall"]["max"]["error"] == pytest.approx(want["max"], rel=1e-8)
    d = np.abs(as_f64(test) - as_f64(ref))
    y, x, c = np.unravel_index(np.argmax(d), d.shape)  # first largest in scan order
    assert (rep["overall"]["max"]["x"], rep["overall"]["max"]["y"]) == (x, y)
    assert rep["overall"]["max"]["channel"] == "RGB"[c]
    assert rep["channels"] == ["R", "G", "B"]
    assert rep["pixels"] == {"total": 48, "masked_out": 0, "non_finite": 0, "compared": 48}
    assert rep["peak"] == pytest.approx(ref.max(), rel=1e-8)
    for i, ch in enumerate(rep["per_channel"]):
        assert ch["channel"] == "RGB"[i]
        assert ch["mse"] == pytest.approx(np.mean(d[..., i] ** 2), rel=1e-8)
        assert ch["mae"] == pytest.approx(np.mean(d[..., i]), rel=1e-8)
    assert rep["verdict"] == "PASS" and rep["metric"] == "mse"
    assert rep["warn"] is None and rep["fail"] is None


def test_json_identical_images_have_null_psnr(pair):
    _, _, _, rf = pair
    rep, code = report(rf, rf)
    assert code == 0
    assert rep["overall"]["mse"] == 0 and rep["overall"]["psnr"] is None


def test_csv_columns(pair):
    test, ref, tf, rf = pair
    r = imgdiff(tf, rf, "--csv", "--metric", "rmse", "--fail", "0.01")
    assert r.returncode == 2
    lines = r.stdout.splitlines()
    assert len(lines) == 2
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    assert len(rows) == 1
    row = rows[0]
    per_channel = [f"{m}_c{i}" for m in ("mse", "rmse", "mae", "relmse", "psnr", "max") for i in range(3)]
    assert list(row) == (
        "test reference width height channels pixels masked_out non_finite_pixels compared_pixels peak "
        "mse rmse mae relmse psnr max max_x max_y max_channel".split()
        + per_channel
        + "test_nan test_inf ref_nan ref_inf metric value warn fail verdict".split()
    )
    want = expected_metrics(test, ref)
    assert float(row["mse"]) == pytest.approx(want["mse"], rel=1e-8)
    assert float(row["value"]) == pytest.approx(want["rmse"], rel=1e-8)
    assert (row["channels"], row["metric"], row["warn"], row["fail"], row["verdict"]) == (
        "R G B", "rmse", "", "0.01", "FAIL")
    assert row["test"] == str(tf) and row["compared_pixels"] == "48"


def test_csv_columns_stay_for_one_channel(tmp_path):
    a = write(tmp_path / "a.exr", np.full((2, 2, 1), 0.5))
    b = write(tmp_path / "b.exr", np.full((2, 2, 1), 0.25))
    row = next(csv.DictReader(io.StringIO(imgdiff(a, b, "--csv").stdout)))
    assert row["mse_c0"] == "0.0625" and row["mse_c1"] == "" and row["max_c2"] == ""
    assert row["channels"] == "Y"


# --- NaN and Inf ------------------------------------------------------------


def test_nan_in_test_fails_and_is_left_out(tmp_path, pair):
    test, ref, _, rf = pair
    bad = test.copy()
    bad[2, 3, 1] = np.nan
    bad[4, 0, 0] = np.inf
    tf = write(tmp_path / "nan.exr", bad)
    rep, code = report(tf, rf)
    assert code == 2 and rep["verdict"] == "FAIL"
    assert rep["nan"] == {"test": 1, "reference": 0}
    assert rep["inf"] == {"test": 1, "reference": 0}
    assert rep["pixels"]["non_finite"] == 2 and rep["pixels"]["compared"] == 46
    keep = np.ones((6, 8), bool)
    keep[2, 3] = keep[4, 0] = False
    d = as_f64(test)[keep] - as_f64(ref)[keep]
    assert rep["overall"]["mse"] == pytest.approx(np.mean(d * d), rel=1e-8)


def test_inf_in_reference_only_warns(tmp_path, pair):
    test, ref, tf, _ = pair
    bad = ref.copy()
    bad[0, 0, 2] = np.inf
    rf = write(tmp_path / "inf.exr", bad)
    rep, code = report(tf, rf)
    assert code == 1 and rep["inf"] == {"test": 0, "reference": 1}


# --- diff images ------------------------------------------------------------


def test_diff_image_exr_holds_test_minus_ref_exactly(tmp_path, pair):
    test, ref, tf, rf = pair
    out = tmp_path / "diff.exr"
    assert imgdiff(tf, rf, "--diff-image", out).returncode == 0
    pixels, names, meta = read(out)
    assert names == ["R", "G", "B"]
    assert pixels.dtype == np.float32 and pixels.shape == (6, 8, 3)
    assert np.array_equal(pixels, test - ref)  # float32 subtraction, bit for bit
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith("diff")] == ["diff.exr"]  # no temporary left


def test_diff_image_png_false_colour(tmp_path, pair):
    test, ref, tf, rf = pair
    out = tmp_path / "diff.png"
    assert imgdiff(tf, rf, "--diff-image", out).returncode == 0
    pixels, names, meta = read(out)
    assert pixels.shape == (6, 8, 3)
    err = np.abs(as_f64(test) - as_f64(ref)).max(axis=2)
    assert float(meta["ibl:diff-high"]) == pytest.approx(err.max(), rel=1e-8)
    assert float(meta["ibl:diff-low"]) == pytest.approx(err.max() * 1e-4, rel=1e-8)
    assert "log10" in meta["ibl:diff-map"]
    # The ramp is ordered in lightness: sorting by error sorts by brightness.
    lum = pixels @ np.array([0.2126, 0.7152, 0.0722])
    order = np.argsort(err, axis=None)
    assert np.all(np.diff(lum.ravel()[order]) >= -1.5 / 255)
    assert lum.ravel()[order[-1]] == lum.max()


# --- mask -------------------------------------------------------------------


def test_mask_alpha(tmp_path, pair):
    test, ref, tf, _ = pair
    alpha = np.zeros((6, 8, 1), np.float32)
    alpha[:, :5] = 1.0
    alpha[0, 0] = 0.25  # partial coverage still counts
    rf = write(tmp_path / "ref_rgba.exr", np.concatenate([ref, alpha], axis=2))
    rep, code = report(tf, rf, "--mask", "alpha")
    assert code == 0
    assert rep["mask"] == "alpha"
    assert rep["pixels"]["compared"] == 30 and rep["pixels"]["masked_out"] == 18
    d = as_f64(test)[:, :5] - as_f64(ref)[:, :5]
    assert rep["overall"]["mse"] == pytest.approx(np.mean(d * d), rel=1e-8)
    # Without --mask the alpha channel is simply not compared.
    rep_all, _ = report(tf, rf)
    assert rep_all["pixels"]["compared"] == 48
    assert rep_all["overall"]["mse"] == pytest.approx(expected_metrics(test, ref)["mse"], rel=1e-8)
    # The masked diff image is 0 outside the mask.
    out = tmp_path / "masked.exr"
    assert imgdiff(tf, rf, "--mask", "alpha", "--diff-image", out).returncode == 0
    pixels, _, _ = read(out)
    assert np.all(pixels[:, 5:] == 0) and np.array_equal(pixels[:, :5], test[:, :5] - ref[:, :5])


def test_mask_alpha_needs_reference_alpha(pair):
    _, _, tf, rf = pair
    r = imgdiff(tf, rf, "--mask", "alpha")
    assert r.returncode == 3
    assert r.stderr.startswith(f"imgdiff: {rf}: ") and "alpha" in r.stderr


# --- other tools ------------------------------------------------------------


def im_reads_exr():
    r = subprocess.run(["convert-im6.q16hdri", "-list", "format"], capture_output=True, text=True)
    return re.search(r"^\s*EXR\*?\s", r.stdout, re.M) is not None


def im_metric(metric, a, b):
    r = subprocess.run([IM_COMPARE, "-precision", "15", "-metric", metric, str(a), str(b), "null:"],
                       capture_output=True, text=True, timeout=scaled(60))
    assert r.returncode in (0, 1), r.stderr  # 1: the images differ
    m = re.fullmatch(r"\s*(\S+) \((\S+)\)\s*", r.stderr)
    assert m, r.stderr
    return float(m.group(1)), float(m.group(2))


@pytest.mark.skipif(IM_COMPARE is None, reason="ImageMagick's HDRI compare is not installed")
@pytest.mark.parametrize("ext", ["tif", "exr"])
def test_mse_agrees_with_imagemagick(tmp_path, ext):
    if ext == "exr" and not im_reads_exr():
        pytest.skip("this ImageMagick has no EXR coder")
    rng = np.random.default_rng(11)
    # ImageMagick 6 reads EXR through half-float RGBA: use values exact in half
    # (multiples of 1/2048 in [0, 1)) so both tools see the same numbers.
    test = (np.floor(rng.random((17, 23, 3)) * 2048) / 2048).astype(np.float32)
    ref = (np.floor(rng.random((17, 23, 3)) * 2048) / 2048).astype(np.float32)
    a = write(tmp_path / f"a.{ext}", test)
    b = write(tmp_path / f"b.{ext}", ref)
    rep, _ = report(a, b)
    absolute, normalised = im_metric("MSE", a, b)
    assert normalised == pytest.approx(rep["overall"]["mse"], rel=1e-6)
    assert absolute == pytest.approx(rep["overall"]["mse"] * 65535, rel=1e-6)
    assert im_metric("RMSE", a, b)[1] == pytest.approx(rep["overall"]["rmse"], rel=1e-6)
    assert im_metric("MAE", a, b)[1] == pytest.approx(rep["overall"]["mae"], rel=1e-6)
    assert im_metric("PAE", a, b)[1] == pytest.approx(rep["overall"]["max"]["error"], rel=1e-6)


def idiff_numbers(a, b):
    r = subprocess.run([IDIFF, "-v", str(a), str(b)], capture_output=True, text=True, timeout=scaled(120))
    assert r.returncode in (0, 1, 2), r.stdout + r.stderr
    out = r.stdout
    num = r"([-+0-9.eE]+|inf|nan)"
    mx = re.search(r"Max error\s*=\s*" + num + r" @ \((\d+), (\d+), (\w+)\)", out)
    assert mx, out
    return {
        "mae": re.search(r"Mean error = " + num, out).group(1),
        "rmse": re.search(r"RMS error = " + num, out).group(1),
        "psnr": re.search(r"Peak SNR = " + num, out).group(1),
        "max": mx.group(1),
        "at": (int(mx.group(2)), int(mx.group(3)), mx.group(4)),
    }


def agrees_with_6_digits(ours, printed):
    """idiff prints %g: 6 significant digits, so at most half a unit in the 6th digit off."""
    return abs(ours - float(printed)) <= 5.000001e-6 * abs(float(printed)) + 1e-300


def check_against_idiff(a, b, test, ref):
    theirs = idiff_numbers(a, b)
    peak = max(1.0, float(test.max()), float(ref.max()))  # idiff's PSNR peak
    rep, _ = report(a, b, "--peak", repr(peak))
    o = rep["overall"]
    for key in ("mae", "rmse"):
        assert agrees_with_6_digits(o[key], theirs[key]), (key, o[key], theirs[key])
    # idiff: 20 log10(peak / rms) is our 10 log10(peak^2 / mse).
    assert agrees_with_6_digits(o["psnr"], theirs["psnr"]), (o["psnr"], theirs["psnr"])
    assert agrees_with_6_digits(o["max"]["error"], theirs["max"])
    assert (o["max"]["x"], o["max"]["y"], o["max"]["channel"]) == theirs["at"]


@pytest.mark.skipif(IDIFF is None, reason="OpenImageIO's idiff is not installed")
def test_rmse_and_max_agree_with_idiff(tmp_path):
    rng = np.random.default_rng(3)
    test = rng.random((20, 30, 3)).astype(np.float32)
    ref = (test + rng.normal(0, 0.05, test.shape)).astype(np.float32)
    a = write(tmp_path / "a.exr", test)
    b = write(tmp_path / "b.exr", ref)
    check_against_idiff(a, b, test, ref)


@pytest.mark.skipif(IDIFF is None or not (STUDIO_LIGHTS / "city.exr").exists(),
                    reason="needs idiff and Blender's studio lights")
def test_real_hdr_images_agree_with_idiff():
    a, b = STUDIO_LIGHTS / "city.exr", STUDIO_LIGHTS / "forest.exr"
    test, _, _ = read(a)
    ref, _, _ = read(b)
    assert test.shape == (512, 1024, 3)
    check_against_idiff(a, b, test, ref)
    rep, _ = report(a, b)
    want = expected_metrics(test, ref)
    for key in ("mse", "mae", "relmse", "psnr"):
        assert rep["overall"][key] == pytest.approx(want[key], rel=1e-8), key

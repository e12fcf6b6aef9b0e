"""envcdf end to end: the CLI, the cache file read back independently, and
the distribution checked against the numpy model of the conventions."""
import json
import struct

import numpy as np
import pytest

from conftest import cube_solid_angles, latlong_solid_angles, read_exr, run, write_exr

STRIP = {"brdfibl:cubeLayout": "strip", "brdfibl:faceOrder": "+X -X +Y -Y +Z -Z"}


def read_envcdf(path):
    """(header dict, cells as a structured array) parsed from the documented layout."""
    data = path.read_bytes()
    assert data[:8] == b"IBLENVCD"
    version, header_bytes, src_hash, face, channels, weighting, flags = struct.unpack_from("<IIQIIII", data, 8)
    total, sampled, mean, cells, nsrc, nopt = struct.unpack_from("<dddQII", data, 40)
    table = np.frombuffer(data, dtype=[("alias", "<u4"), ("hi", "<u4"), ("lo", "<u4"), ("p", "<f4")],
                          offset=header_bytes)
    assert len(table) == cells
    return dict(version=version, hash=src_hash, face=face, channels=channels, weighting=weighting, flags=flags,
                total=total, sampled=sampled, mean=mean, cells=cells, header_bytes=header_bytes), table


def info(path):
    return json.loads(run("envcdf", "info", path, "--json").stdout)


def write_strip(path, faces):
    """faces (6, F, F, 3) -> strip EXR with the cube metadata."""
    f = faces.shape[1]
    write_exr(path, np.concatenate(list(faces), axis=1).reshape(f, 6 * f, 3), STRIP)


def numpy_probabilities(faces):
    lum = faces[..., 0] * 0.2126 + faces[..., 1] * 0.7152 + faces[..., 2] * 0.0722
    w = np.abs(lum.astype(np.float64)) * cube_solid_angles(faces.shape[1])[None]
    return (w / w.sum()).reshape(-1)


def texel_of(d, f):
    """Texel index (face * F + j) * F + i of each direction, from the face table in CONVENTIONS."""
    ax = np.argmax(np.abs(d), axis=1)
    x, y, z = d[:, 0], d[:, 1], d[:, 2]
    face = np.where(ax == 0, np.where(x >= 0, 0, 1), np.where(ax == 1, np.where(y >= 0, 2, 3), np.where(z >= 0, 4, 5)))
    ma = np.abs(d[np.arange(len(d)), ax])
    sc = np.choose(face, [-z, z, x, x, x, -x])
    tc = np.choose(face, [-y, -y, z, -z, -y, -y])
    i = np.clip(((sc / ma + 1) / 2 * f).astype(int), 0, f - 1)
    j = np.clip(((tc / ma + 1) / 2 * f).astype(int), 0, f - 1)
    return (face * f + j) * f + i


def random_faces(f, seed):
    rng = np.random.default_rng(seed)
    return (rng.random((6, f, f, 3)) ** 4 + 0.01).astype(np.float32)


def test_table_matches_numpy_model(tmp_path):
    faces = random_faces(6, 1)
    faces[2, 1, 4] = 1e6  # a sun on +Y
    write_strip(tmp_path / "c.exr", faces)
    run("envcdf", "build", tmp_path / "c.exr", "-o", tmp_path / "c.envcdf")
    head, table = read_envcdf(tmp_path / "c.envcdf")
    assert head["version"] == 3 and head["face"] == 6 and head["flags"] == 0
    np.testing.assert_allclose(table["p"], numpy_probabilities(faces), rtol=2e-6)
    # The table's own integers give the same probabilities (independent enumeration).
    n = len(table)
    t = table["hi"].astype(np.float64) * 2.0 ** -32 + table["lo"].astype(np.float64) * 2.0 ** -64
    self_alias = table["alias"] == np.arange(n)
    p = np.where(self_alias, 1.0, t)
    np.add.at(p, table["alias"][~self_alias], 1.0 - t[~self_alias])
    # Weights are rounded to float before the (exact) table is built: 2^-24 relative.
    np.testing.assert_allclose(p / n, numpy_probabilities(faces), rtol=3e-7)
    lum = faces[..., 0] * 0.2126 + faces[..., 1] * 0.7152 + faces[..., 2] * 0.0722
    assert head["total"] == pytest.approx((lum * cube_solid_angles(6)[None]).sum(), rel=1e-6)


@pytest.mark.parametrize("extra", [[], ["--face-size", "20"]])
def test_latlong_input_is_converted_as_latlong2cube_does(tmp_path, extra):
    rng = np.random.default_rng(2)
    write_exr(tmp_path / "ll.exr", (rng.random((64, 128, 3)) ** 3).astype(np.float32))
    run("envcdf", "build", tmp_path / "ll.exr", "-o", tmp_path / "a.envcdf", *extra)
    run("latlong2cube", tmp_path / "ll.exr", "-o", tmp_path / "cube.exr", *extra)
    run("envcdf", "build", tmp_path / "cube.exr", "-o", tmp_path / "b.envcdf")
    ia, ib = info(tmp_path / "a.envcdf"), info(tmp_path / "b.envcdf")
    assert ia["sourceHash"] == ib["sourceHash"] and ia["faceSize"] == ib["faceSize"]
    assert ia["faceSize"] == (20 if extra else 48)
    (_, ta), (_, tb) = read_envcdf(tmp_path / "a.envcdf"), read_envcdf(tmp_path / "b.envcdf")
    assert ta.tobytes() == tb.tobytes()


def test_info_text_and_json(tmp_path):
    write_strip(tmp_path / "c.exr", random_faces(4, 3))
    run("envcdf", "build", tmp_path / "c.exr", "-o", tmp_path / "c.envcdf", "--weight", "max", "--mis-compensation")
    j = info(tmp_path / "c.envcdf")
    assert j["weighting"] == "max" and j["misCompensation"] is True and j["faceSize"] == 4
    assert j["compensationMean"] > 0 and j["sampledPower"] < j["totalPower"]
    assert j["buildOptions"] == "--weight max --mis-compensation"
    head, _ = read_envcdf(tmp_path / "c.envcdf")
    assert j["sourceHash"] == f"{head['hash']:016x}" and head["flags"] == 1
    text = run("envcdf", "info", tmp_path / "c.envcdf").stdout
    assert "mis compensation:  yes" in text and "face size:         4" in text


def test_samples_follow_the_table(tmp_path):
    f = 5
    faces = random_faces(f, 4)
    write_strip(tmp_path / "c.exr", faces)
    run("envcdf", "build", tmp_path / "c.exr", "-o", tmp_path / "c.envcdf")
    run("envcdf", "sample", tmp_path / "c.envcdf", "--count", 20000, "--seed", 3, "-o", tmp_path / "s.csv")
    s = np.genfromtxt(tmp_path / "s.csv", delimiter=",", names=True)
    assert len(s) == 20000 and np.array_equal(s["sample"], np.arange(20000))
    d = np.stack([s["x"], s["y"], s["z"]], axis=-1)
    np.testing.assert_allclose(np.linalg.norm(d, axis=-1), 1, atol=1e-6)
    # The texel each direction falls in (numpy model of the face table) is the one reported.
    k = (s["face"].astype(int) * f + s["j"].astype(int)) * f + s["i"].astype(int)
    assert np.mean(texel_of(d, f) == k) > 0.999  # directions rounded onto an edge may go either way
    # pdf = P * F^2/4 * (1 + a^2 + b^2)^(3/2), a, b from the direction's major axis.
    ma = np.max(np.abs(d), axis=1)
    r2 = 1 / (ma * ma)  # 1 + a^2 + b^2 = |d|^2 / ma^2
    expected = numpy_probabilities(faces)[k] * f * f / 4 * r2 ** 1.5
    np.testing.assert_allclose(s["pdf"], expected, rtol=1e-4)
    # Deterministic for a seed, different for another.
    run("envcdf", "sample", tmp_path / "c.envcdf", "--count", 20000, "--seed", 3, "-o", tmp_path / "s2.csv")
    assert (tmp_path / "s2.csv").read_bytes() == (tmp_path / "s.csv").read_bytes()
    run("envcdf", "sample", tmp_path / "c.envcdf", "--count", 20000, "--seed", 4, "-o", tmp_path / "s3.csv")
    assert (tmp_path / "s3.csv").read_bytes() != (tmp_path / "s.csv").read_bytes()


def test_pdf_image_integrates_to_one(tmp_path):
    write_strip(tmp_path / "c.exr", random_faces(8, 5))
    run("envcdf", "build", tmp_path / "c.exr", "-o", tmp_path / "c.envcdf")
    run("envcdf", "pdf-image", tmp_path / "c.envcdf", "-o", tmp_path / "p.exr", "--width", 2048)
    pdf, _ = read_exr(tmp_path / "p.exr")
    assert pdf.shape == (1024, 2048, 1)
    assert (pdf[..., 0] * latlong_solid_angles(2048, 1024)).sum() == pytest.approx(1.0, abs=2e-3)


def test_black_map_samples_uniformly(tmp_path):
    write_strip(tmp_path / "black.exr", np.zeros((6, 4, 4, 3), np.float32))
    r = run("envcdf", "build", tmp_path / "black.exr", "-o", tmp_path / "b.envcdf")
    assert "no power" in r.stderr
    j = info(tmp_path / "b.envcdf")
    assert j["uniformFallback"] is True and j["totalPower"] == 0
    run("envcdf", "sample", tmp_path / "b.envcdf", "--count", 1000, "-o", tmp_path / "s.csv")
    s = np.genfromtxt(tmp_path / "s.csv", delimiter=",", names=True)
    np.testing.assert_allclose(s["pdf"], 1 / (4 * np.pi), rtol=1e-6)


def one_line_error(r, path):
    assert r.returncode != 0
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"envcdf: {path}: "), r.stderr
    return lines[0]


def test_invalid_texels_follow_latlong2cube_rule(tmp_path):
    faces = random_faces(4, 6)
    faces[1, 2, 2, 1] = np.nan
    write_strip(tmp_path / "nan.exr", faces)
    out = tmp_path / "n.envcdf"
    msg = one_line_error(run("envcdf", "build", tmp_path / "nan.exr", "-o", out, check=False), tmp_path / "nan.exr")
    assert "--sanitize" in msg
    assert list(tmp_path.glob("n.envcdf*")) == []  # no partial output
    r = run("envcdf", "build", tmp_path / "nan.exr", "-o", out, "--sanitize")
    assert "set 1 NaN" in r.stderr and out.exists()


def test_bad_cache_files_are_refused(tmp_path):
    write_strip(tmp_path / "c.exr", random_faces(3, 7))
    good = tmp_path / "c.envcdf"
    run("envcdf", "build", tmp_path / "c.exr", "-o", good)
    data = good.read_bytes()
    cases = {
        "magic.envcdf": (b"XXXXXXXX" + data[8:], "wrong magic"),
        "version.envcdf": (data[:8] + struct.pack("<I", 4) + data[12:], "newer than this build reads"),
        "old.envcdf": (data[:8] + struct.pack("<I", 1) + data[12:], "older than this build reads"),
        "short.envcdf": (data[:-5], "truncated"),
    }
    for name, (content, what) in cases.items():
        (tmp_path / name).write_bytes(content)
        for verb in (["info"], ["pdf-image"], ["sample", "--count", "4"]):
            args = verb[:1] + [tmp_path / name] + verb[1:] + ([] if verb[0] == "info" else ["-o", tmp_path / "o"])
            msg = one_line_error(run("envcdf", *args, check=False), tmp_path / name)
            assert what in msg and "envcdf build" in msg
    assert not (tmp_path / "o").exists()
    one_line_error(run("envcdf", "info", tmp_path / "missing.envcdf", check=False), tmp_path / "missing.envcdf")

"""Measured BRDFs (docs/measured-brdfs.md): the tabulated twins of lambert and
of ggx (alpha 0.3), written by brdf-tabulate in MERL's layout, rendered against
the analytic originals in every mode; tabulated sampling through
brdf-compile --check and its cache; bad files as one-line errors."""
import struct

import numpy as np
import pytest

from conftest import SOURCE_DIR, read_exr, render_file, run

BRDFS = SOURCE_DIR / "brdfs"
STUDIO = SOURCE_DIR / "envmaps" / "studio.exr"
RES = 32
TWINS = ["lambert", "ggx"]
MERL_BYTES = 12 + 90 * 90 * 180 * 3 * 8


@pytest.fixture(scope="module")
def twins(tmp_path_factory):
    """lambert-twin.binary and ggx-twin.binary (ggx.brdf's default alpha is 0.3)."""
    tmp = tmp_path_factory.mktemp("twins")
    out = {}
    for name in TWINS:
        out[name] = tmp / f"{name}-twin.binary"
        run("brdf-tabulate", BRDFS / f"{name}.brdf", *(["--param", "alpha=0.3"] if name == "ggx" else []),
            "-o", out[name])
        assert out[name].stat().st_size == MERL_BYTES
    return out


def sphere_mask(n):
    x = ((np.arange(n) + 0.5) / n * 2 - 1) * 1.1
    xx, yy = np.meshgrid(x, -x)
    return xx * xx + yy * yy < 1


def render_all(tmp_path, files, *args, variance=True):
    """One brdf-render call for several files (PATH-<stem> each): {stem: (rgb, variance, attrs)}."""
    out = tmp_path / "r"
    run("brdf-render", *files, "--quiet", "--resolution", RES, "--export", out,
        *(["--variance"] if variance else []), *args)
    result = {}
    for f in files:
        stem = f.stem
        pixels, attrs = read_exr(f"{out}-{stem}.exr")
        var = read_exr(f"{out}-{stem}.variance.exr")[0][..., :3] if variance else None
        result[stem] = (pixels[..., :3], var, attrs)
    return result


def render(tmp_path, name, brdf, *args, variance=False):
    """One file: (rgb, variance or None, attrs)."""
    _, out = render_file(tmp_path, name, brdf, "--resolution", RES, *(["--variance"] if variance else []), *args)
    pixels, attrs = read_exr(out)
    var = read_exr(out.with_suffix(".variance.exr"))[0][..., :3] if variance else None
    return pixels[..., :3], var, attrs


def analytic_and_twins(twins):
    return [BRDFS / f"{n}.brdf" for n in TWINS] + [twins[n] for n in TWINS]


def test_directional_twins_match_within_the_table_resolution(tmp_path, twins):
    """No noise here: the difference is the table's. Lambert is exact (a constant
    table); ggx alpha 0.3 in nearest cells: median error under 2%, 90% of the lit
    pixels under 5%, none over 15%, the sphere's mean within 1%."""
    mask = sphere_mask(RES)
    r = render_all(tmp_path, analytic_and_twins(twins), "--mode", "directional", variance=False)
    for name in TWINS:
        (a, _, _), (t, _, attrs) = r[name], r[f"{name}-twin"]
        assert attrs["brdfibl:measuredSampling"] == "cosine"
        x, y = t[mask], a[mask]
        lit = y[:, 1] > 1e-3
        assert lit.sum() > 0.6 * mask.sum()
        rel = np.abs(x - y)[lit] / y[lit]
        if name == "lambert":
            assert rel.max() < 1e-5, rel.max()
        else:
            assert np.median(rel) < 0.02 and np.percentile(rel, 90) < 0.05 and rel.max() < 0.15, (
                np.median(rel), np.percentile(rel, 90), rel.max())
        assert abs(x.mean() / y.mean() - 1) < 0.01


def test_convolution_twins_match_within_the_table_resolution(tmp_path, twins):
    """The convolution mode (deterministic, studio map): lambert's twin is exact
    but for the silhouette's missing cells (median under 1e-5, max under 1%);
    ggx alpha 0.3: median under 1%, 90% of lit pixels under 2%, none over 5%,
    the sphere's mean within 1% (measured: 0.10%, 0.16%, 0.27%, 0.09%)."""
    mask = sphere_mask(RES)
    r = render_all(tmp_path, analytic_and_twins(twins), "--mode", "convolution", "--ibl", STUDIO, variance=False)
    for name in TWINS:
        (a, _, _), (t, _, attrs) = r[name], r[f"{name}-twin"]
        assert attrs["brdfibl:nanCount"] == "0"
        x, y = t[mask], a[mask]
        lit = y[:, 1] > 1e-3 * y[:, 1].max()
        assert lit.sum() > 0.5 * mask.sum()
        rel = np.abs(x - y)[lit] / y[lit]
        if name == "lambert":
            assert np.median(rel) < 1e-5 and rel.max() < 0.01, (np.median(rel), rel.max())
        else:
            assert np.median(rel) < 0.01 and np.percentile(rel, 90) < 0.02 and rel.max() < 0.05, (
                np.median(rel), np.percentile(rel, 90), rel.max())
        assert abs(x.mean() / y.mean() - 1) < 0.01


def assert_agree(t, vt, a, va, what):
    """The twin and the analytic render agree: the sphere's mean radiance within
    1% plus 4 standard errors, and pixels within their noise (rms z under 1.3)."""
    mask = sphere_mask(RES)
    d, v = (t - a)[mask], (vt + va)[mask]
    mean = a[mask].mean()
    se = np.sqrt(v.sum()) / d.size
    assert abs(d.mean()) < 0.01 * mean + 4 * se, (what, d.mean() / mean, se / mean)
    z = d / np.sqrt(v + 1e-20)
    assert np.sqrt(np.mean(z * z)) < 1.3, (what, np.sqrt(np.mean(z * z)))


@pytest.mark.parametrize("mode", ["mis", "brdf-is", "env-is", "uniform"])
def test_twins_agree_with_the_analytic_originals(tmp_path, twins, mode):
    common = ["--ibl", STUDIO, "--mode", mode, "--samples", "1024", "--seed", "3"]
    r = render_all(tmp_path, analytic_and_twins(twins), *common)
    for name in TWINS:
        assert r[f"{name}-twin"][2]["brdfibl:nanCount"] == "0"
        assert_agree(*r[f"{name}-twin"][:2], *r[name][:2], f"{name} {mode} cosine")
    if mode not in ("mis", "brdf-is"):
        return
    (tmp_path / "tab").mkdir()
    tab = render_all(tmp_path / "tab", [twins[n] for n in TWINS], *common, "--measured-sampling", "tabulated")
    for name in TWINS:
        assert tab[f"{name}-twin"][2]["brdfibl:measuredSampling"] == "tabulated"
        assert_agree(*tab[f"{name}-twin"][:2], *r[name][:2], f"{name} {mode} tabulated")
    if mode == "brdf-is":  # and the data's own distribution beats cosine sampling on the glossy twin
        mask = sphere_mask(RES)
        vt, vc = tab["ggx-twin"][1][mask].mean(), r["ggx-twin"][1][mask].mean()
        assert vt < 0.5 * vc, (vt, vc)


def test_check_passes_on_twins_and_the_cache_is_built_once(tmp_path, twins):
    # brdf-compile writes the cache next to the data; use a copy so the fixture stays clean.
    data = tmp_path / "ggx.binary"
    data.write_bytes(twins["ggx"].read_bytes())
    proc = run("brdf-compile", data, "--check", "--measured-sampling", "tabulated")
    assert "PASS" in proc.stdout  # chi-square and pdf consistency (unit tests cover the cosine default too)
    cache = tmp_path / "ggx.binary.sampling"
    assert cache.exists()
    stamp = cache.stat().st_mtime_ns
    run("brdf-compile", data, "--check", "--measured-sampling", "tabulated")
    assert cache.stat().st_mtime_ns == stamp  # read, not rebuilt
    # Another table under the same cache name: refused, with the way to rebuild.
    data.write_bytes(twins["lambert"].read_bytes())
    proc = run("brdf-compile", data, "--check", "--measured-sampling", "tabulated", check=False)
    assert proc.returncode != 0
    assert "built from another table" in proc.stderr and "delete it" in proc.stderr


def bad_file(path, kind, good):
    b = bytearray(good.read_bytes())
    if kind == "header":
        b[0:12] = struct.pack("<3i", 90, 90, 360)
    elif kind == "truncated":
        b = b[:len(b) // 2]
    elif kind == "long":
        b += b"\0" * 8
    elif kind == "nan":
        b[12 + 8 * 1000:12 + 8 * 1001] = struct.pack("<d", float("nan"))
    elif kind == "tiny":
        b = b[:7]
    path.write_bytes(bytes(b))
    return path


@pytest.mark.parametrize("kind,message", [("header", "header dimensions 90 x 90 x 360"), ("truncated", "truncated"),
                                          ("long", "bytes after the table"), ("nan", "NaN entry in the red plane"),
                                          ("tiny", "shorter than its 12-byte header")])
def test_bad_files_are_one_line_errors_and_no_output(tmp_path, twins, kind, message):
    bad = bad_file(tmp_path / f"{kind}.binary", kind, twins["lambert"])
    out = tmp_path / "out"
    for tool, args in [("brdf-render", ["--export", out, "--resolution", "8"]), ("brdf-compile", ["--check"])]:
        proc = run(tool, bad, *args, check=False)
        assert proc.returncode == 1, proc.stderr
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"{tool}: {bad}: ") and message in lines[0], proc.stderr
    assert not list(tmp_path.glob("out*"))


def test_measured_data_refuse_params_and_brdfc(tmp_path, twins):
    proc = run("brdf-render", twins["lambert"], "--param", "alpha=0.1", "--export", tmp_path / "o", check=False)
    assert proc.returncode != 0 and "measured data have no parameters" in proc.stderr
    proc = run("brdf-compile", twins["lambert"], "-o", tmp_path / "x.brdfc", check=False)
    assert proc.returncode != 0 and "no .brdfc" in proc.stderr
    proc = run("brdf-render", twins["lambert"], "--measured-sampling", "fancy", "--export", tmp_path / "o",
               check=False)
    assert proc.returncode != 0 and "cosine or tabulated" in proc.stderr
    assert not list(tmp_path.glob("o*")) and not (tmp_path / "x.brdfc").exists()


def test_tabulate_refuses_measured_input_and_bad_output_names(tmp_path, twins):
    proc = run("brdf-tabulate", twins["lambert"], "-o", tmp_path / "x.binary", check=False)
    assert proc.returncode != 0 and "measured data already" in proc.stderr
    proc = run("brdf-tabulate", BRDFS / "lambert.brdf", "-o", tmp_path / "x.exr", check=False)
    assert proc.returncode != 0 and ".binary" in proc.stderr


# ---- MIT CSAIL anisotropic .dat ----

MIT_DIMS = "24,24,96,48"  # coarser than the dataset's 45,45,180,90: 32 MB, seconds to tabulate
WARD = ["--param", "alpha=0.3", "--param", "anisotropy=0.8"]


@pytest.fixture(scope="module")
def ward_twin(tmp_path_factory):
    out = tmp_path_factory.mktemp("mit") / "ward-twin.dat"
    run("brdf-tabulate", BRDFS / "ward.brdf", *WARD, "--mit-dims", MIT_DIMS, "-o", out)
    assert out.stat().st_size == 64 + 24 * 24 * 96 * 48 * 12
    return out


def test_mit_twin_of_anisotropic_ward_round_trips(tmp_path, ward_twin):
    """Directional: the twin holds the anisotropic lobe where the analytic has it
    (median error under 1%, 90% of lit pixels under 15%, the mean within 1%),
    while the isotropic ward (anisotropy 0) is far off (90th percentile over 40%):
    the table's azimuths are the tangent frame's. mis: agrees within noise."""
    mask = sphere_mask(RES)
    a, _, _ = render(tmp_path, "a", BRDFS / "ward.brdf", "--mode", "directional", *WARD)
    t, _, _ = render(tmp_path, "t", ward_twin, "--mode", "directional")
    iso, _, _ = render(tmp_path, "i", BRDFS / "ward.brdf", "--mode", "directional", "--param", "alpha=0.3",
                       "--param", "anisotropy=0")
    y = a[mask]
    lit = y[:, 1] > 1e-3
    rel = np.abs(t[mask] - y)[lit] / y[lit]
    assert np.median(rel) < 0.01 and np.percentile(rel, 90) < 0.15, (np.median(rel), np.percentile(rel, 90))
    assert abs(t[mask].mean() / y.mean() - 1) < 0.01
    rel_iso = np.abs(iso[mask] - y)[lit] / y[lit]
    assert np.percentile(rel_iso, 90) > 0.4
    common = ["--ibl", STUDIO, "--mode", "mis", "--samples", "1024"]
    a, va, _ = render(tmp_path, "am", BRDFS / "ward.brdf", *common, *WARD, variance=True)
    t, vt, _ = render(tmp_path, "tm", ward_twin, *common, variance=True)
    assert_agree(t, vt, a, va, "ward mit mis")
    proc = run("brdf-render", ward_twin, "--measured-sampling", "tabulated", "--export", tmp_path / "x", check=False)
    assert proc.returncode != 0 and "MERL" in proc.stderr


@pytest.mark.parametrize("kind,message", [("dims", "bin count 0 in header field 1"), ("half", "half_data 1"),
                                          ("truncated", "truncated MIT .dat"), ("nan", "NaN entry in the red plane")])
def test_bad_mit_files_are_one_line_errors(tmp_path, kind, message):
    dims = (2, 2, 4, 4)
    header = list(dims) + [0, 0, 1, 0, 0, 0, 3, 0, 0, 0, 0, 0]
    data = np.full(2 * 2 * 4 * 4 * 3, 0.1, np.float32)
    if kind == "dims":
        header[1] = 0
    elif kind == "half":
        header[9] = 1
    elif kind == "nan":
        data[5] = np.nan
    b = struct.pack("<16i", *header) + data.tobytes()
    if kind == "truncated":
        b = b[:-4]
    bad = tmp_path / f"{kind}.dat"
    bad.write_bytes(b)
    proc = run("brdf-render", bad, "--export", tmp_path / "o", "--resolution", "8", check=False)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 1 and len(lines) == 1 and message in lines[0], proc.stderr
    assert not list(tmp_path.glob("o*"))
    good = tmp_path / "good.dat"
    good.write_bytes(struct.pack("<16i", *dims, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0, 0, 0) +
                     np.full(2 * 2 * 4 * 4 * 3, 0.1, np.float32).tobytes())
    run("brdf-render", good, "--export", tmp_path / "g", "--resolution", "8", "--samples", "4", "--quiet")

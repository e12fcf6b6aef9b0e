"""The variance image's float sums must not overflow silently (issue 18, item 3). A sample
value more than about 1.8e19 from its pixel's shift squares past FLT_MAX; the sample itself is finite, so the NaN/Inf
check does not count it, and the variance was Inf, or 0 where the sum overflowed too, with
nothing said. brdf-render now counts those pixels (brdfibl:overflowPixels), sets their
variance to +Inf and says so on stderr."""
import numpy as np
import pytest

from conftest import SOURCE_DIR, read_exr, run, write_exr

BRDFS = SOURCE_DIR / "brdfs"


@pytest.mark.parametrize("radiance,overflows", [(1e20, True), (1e15, False)])
@pytest.mark.parametrize("mode", ["uniform", "brdf-is", "mis"])
def test_overflowing_sums_are_counted_and_reported(tmp_path, radiance, overflows, mode):
    # A constant map: lambert's sample values are about 2 x radiance (uniform), radiance (brdf-is).
    # The squares are taken about each pixel's first sample (test_variance_precision.py): brdf-is'
    # values are equal here but for float rounding, so nothing overflows and the variance is that of
    # the rounding (a relative spread under 1e-6).
    overflows = overflows and mode != "brdf-is"
    ibl = tmp_path / "bright.exr"
    write_exr(ibl, np.full((8, 16, 3), radiance, np.float32))
    out = tmp_path / "x"
    proc = run("brdf-render", BRDFS / "lambert.brdf", "--ibl", ibl, "--mode", mode, "--resolution", "8",
               "--samples", "16", "--variance", "--background", "transparent", "--export", out)
    x, attrs = read_exr(f"{out}.exr")
    var, _ = read_exr(f"{out}.variance.exr")
    mask = x[..., 3] > 0
    assert attrs["brdfibl:nanCount"] == "0"
    count = int(attrs["brdfibl:overflowPixels"])
    if overflows:
        assert count == mask.sum(), (count, mask.sum())
        assert np.isposinf(var[mask]).all()
        assert "overflowed" in proc.stderr and str(count) in proc.stderr
    else:
        assert count == 0 and np.isfinite(var[mask]).all()
        if mode == "brdf-is":
            assert (var[mask] <= (1e-6 * x[mask][:, :3]) ** 2).all()
        assert "overflowed" not in proc.stderr
    assert np.isfinite(x[mask][:, :3]).all()  # the sums of values themselves stay finite here

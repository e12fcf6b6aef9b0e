"""pipeline/report.py's rules on rows made up here (no renders): time to a target,
efficiency and rank, the three flags, including an exact scene (relMSE 0, the
black map) that must read as reached, not as never."""
import math
import sys

from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "pipeline"))
import report  # noqa: E402


def row(budget, relmse, seconds, spp=16, rel_variance=None, median_ratio=1.0, light_median_ratio=1.0, energy_ratio=1.0,
        nan_count=0.0):
    return {"budget": budget, "relmse": float(relmse), "render_seconds": float(seconds), "spp": float(spp),
            "rel_variance": float(relmse if rel_variance is None else rel_variance), "median_ratio": median_ratio,
            "light_median_ratio": light_median_ratio,
            "energy_ratio": energy_ratio, "nan_count": nan_count, "object_samples": 1000.0 * spp}


def ladder(relmse, variance=None, seconds=None, **kw):
    spps = [4, 16, 64, 256]
    return [row(f"spp{n}", e, (seconds or [0.1, 0.4, 1.6, 6.4])[i], spp=n,
                rel_variance=None if variance is None else variance[i], **kw) for i, (n, e) in enumerate(zip(spps, relmse))]


def test_time_to_interpolates_in_log_log_and_marks_the_bounds():
    rows = ladder([1e-1, 2.5e-2, 6.25e-3, 1.5625e-3])  # relMSE ~ 1/t
    t, how = report.time_to(rows, 1e-2)
    assert how == "" and math.isclose(t, 1.0, rel_tol=1e-9)
    assert report.time_to(rows, 1.0) == (0.1, "<=")
    t, how = report.time_to(rows, 1e-4)  # beyond the last render, along the falling slope
    assert how == "~" and math.isclose(t, 100.0, rel_tol=1e-6)
    flat = ladder([1e-1, 1e-1, 1e-1, 1e-1])
    assert report.time_to(flat, 1e-2)[1] == "never"


def test_an_exact_mode_is_reached_at_once_and_ranks_first():
    exact = ladder([0, 0, 0, 0]) + [row("t0p5", 0, 0.5)]
    assert report.time_to(exact, 1e-3) == (0.1, "<=")
    assert math.isinf(report.efficiency(exact))
    noisy = ladder([1e-1, 2.5e-2, 6.25e-3, 1.5625e-3]) + [row("t0p5", 1e-2, 0.5)]
    eff = {"env-is": report.efficiency(exact), "mis": report.efficiency(exact), "uniform": report.efficiency(noisy)}
    assert report.rank_of("env-is", eff) == report.rank_of("mis", eff) == "1"
    assert report.rank_of("uniform", eff) == "3"
    assert math.isclose(eff["uniform"], 1 / (1e-2 * 0.5))
    # Zero error reached only later: bounded by that render's time.
    late = [row("spp4", 0.2, 0.1, spp=4), row("spp16", 0.0, 0.4, spp=16)]
    assert report.time_to(late, 1e-3) == (0.4, "<=")


def test_the_three_flags():
    unbiased = ladder([1e-1, 2.5e-2, 6.25e-3, 1.5625e-3])
    assert report.flags("mis", unbiased) == []
    # Error flat while the variance estimate falls 4x per 4x samples: biased or under-sampled,
    # with the light it lacks.
    biased = ladder([2e-2, 1.1e-2, 1e-2, 1e-2], variance=[1e-2, 2.5e-3, 6.25e-4, 1.5625e-4], energy_ratio=0.97)
    out = report.flags("brdf-is", biased)
    assert len(out) == 1 and out[0].startswith("biased or under-sampled") and "3% less light" in out[0], out
    # Most pixels far below the reference at the largest rung: cannot reach the peak.
    dark = ladder([3.0, 2.0, 1.5, 1.0], median_ratio=0.05)
    out = report.flags("uniform", dark)
    assert any(f.startswith("cannot reach the integrand's peak") for f in out), out
    assert report.flags("uniform", ladder([3.0, 2.0, 1.5, 1.0], median_ratio=0.95)) == []
    # A small bright light missed where it shines: most pixels right, most of the light not.
    sun = report.flags("brdf-is", ladder([3.0, 2.0, 1.5, 1.0], median_ratio=0.97, light_median_ratio=0.01))
    assert len(sun) == 1 and "light-weighted median at 0.01" in sun[0] and "median pixel" not in sun[0], sun
    # NaN: zeroed samples over all renders are counted.
    nan = ladder([1e-1, 2.5e-2, 6.25e-3, 1.5625e-3], nan_count=3.0)
    assert report.flags("mis", nan) == ["NaN: 12 samples zeroed"]


def test_smoke_check_wants_the_error_to_fall_with_the_samples_time_bought():
    import check_smoke  # noqa: E402 (pipeline/ is on the path above)
    spp = [4, 16, 64, 256]
    ladder_err = [1.5e-1, 4.4e-2, 6.9e-3, 1.5e-3]
    # A loaded machine: the equal-time render bought one pass of 16 spp only; still consistent with 1/spp.
    assert check_smoke.log_log_slope(spp + [16], ladder_err + [3.2e-2]) < -0.5
    # An equal-time render of 7168 spp whose error did not fall (passes lost or not accumulated) is caught.
    assert not check_smoke.log_log_slope(spp + [7168], ladder_err + [5e-2]) < -0.5
    assert not check_smoke.log_log_slope(spp, [1e-2] * 4) < -0.5  # flat: biased or broken
    assert math.isnan(check_smoke.log_log_slope([16, 16], [1e-2, 2e-2]))

"""pipeline/report.py's rules on rows made up here (no renders): time to a target,
efficiency and rank, the three flags, including an exact scene (relMSE 0, the
black map) that must read as reached, not as never; the robust time axis; and the
report's layout: the overview table first, flags grouped by kind, inline code as
HTML code, the three-line summary."""
import math
import re
import sys

from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "pipeline"))
import pipeline_data  # noqa: E402
import report  # noqa: E402


def row(budget, relmse, seconds, spp=16, rel_variance=None, median_ratio=1.0, light_median_ratio=1.0, energy_ratio=1.0,
        nan_count=0.0):
    return {"budget": budget, "sampler": "random", "relmse": float(relmse), "render_seconds": float(seconds),
            "modelled_seconds": float(seconds), "spp": float(spp),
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


def test_the_time_axis_is_samples_times_the_least_cost_per_sample():
    """Millisecond renders whose clock went back and forth (a loaded machine: a 4-spp
    render that waited 1 s for a core) get a time that grows with their samples: the
    mode's least seconds per sample over its renders, as the minimum of repeats."""
    rows = [{**r, "mode": "mis"} for r in ladder([1e-1, 2.5e-2, 6.25e-3, 1.5625e-3], seconds=[1.0, 0.002, 0.009, 0.03])]
    rows.append({**row("t0p2", 2e-3, 0.2, spp=2000), "mode": "mis"})
    rows.append({**row("spp4", 0.1, 5.0, spp=4), "mode": "uniform"})  # another mode's cost is its own
    seconds = pipeline_data.modelled_seconds(rows)
    cost = 0.2 / (1000.0 * 2000)
    assert math.isclose(seconds[-1], 5.0)
    rows, seconds = rows[:-1], seconds[:-1]
    assert all(math.isclose(s, r["object_samples"] * cost) for s, r in zip(seconds, rows))
    assert seconds[:4] == sorted(seconds[:4]) and seconds[0] < seconds[1]  # the raw clock had 0.004 > 0.002
    # The report's times follow that axis, not the raw clock.
    timed = [{**r, "modelled_seconds": s} for r, s in zip(rows, seconds)]
    t, how = report.time_to(timed, 1e-2)
    assert how == "" and 16 * 1000 * cost < t < 64 * 1000 * cost
    assert math.isclose(report.efficiency(timed), 1 / (2e-3 * 2000 * 1000 * cost))


def scene_rows(scene, best, others):
    """One scene's rows: `best` converges as 1/spp, each of `others` (mode: factor) that many times worse."""
    out = []
    for mode, factor in {best: 1.0, **others}.items():
        for r in ladder([f * factor for f in (1e-1, 2.5e-2, 6.25e-3, 1.5625e-3)]) + [row("t0p5", 1e-2 * factor, 0.5)]:
            out.append({**r, "scene": scene, "mode": mode, "brdf": "ggx.brdf", "parameters": "alpha=0.3",
                        "environment": scene.split("@")[1], "view": "front", "theta": 0.0, "phi": 0.0,
                        "renderer": "llvmpipe"})
    return out


def sections(tmp_path):
    rows = scene_rows("ggx@sky@front", "mis", {"env-is": 2.0, "uniform": 50.0})
    rows += scene_rows("lambert@sky@front", "env-is", {"mis": 4.0, "uniform": 1e3})
    # A flag of two kinds: NaN samples, and a peak that uniform cannot reach.
    for r in rows:
        if r["mode"] == "uniform" and r["scene"] == "lambert@sky@front":
            r.update(relmse=r["relmse"] * 1e3, median_ratio=0.05)
        if r["mode"] == "env-is" and r["scene"] == "ggx@sky@front":
            r["nan_count"] = 2.0
    return [report.scene_section(scene, scene_rows_, tmp_path, "plots", "sheets")
            for scene, scene_rows_ in pipeline_data.by_scene(rows).items()]


def test_the_report_opens_with_the_scenes_by_modes_table(tmp_path):
    secs = sections(tmp_path)
    md = report.markdown(secs)
    first_table = md[md.index("| scene |"):].split("\n\n")[0].splitlines()
    assert md.index("| scene |") < md.index("## Flags") < md.index("## ggx@sky@front")
    assert first_table[0] == "| scene | uniform | env-is | mis |"
    ggx = next(line for line in first_table if "ggx@sky@front" in line)
    # env-is twice as noisy at equal time: half as efficient; mis the winner, env-is flagged (NaN).
    assert ggx.split(" | ")[1:] == ["0.02", "0.50 \u2691", "**\u2605 1.00** |"], ggx
    lam = next(line for line in first_table if "lambert@sky@front" in line)
    assert "**\u2605 1.00**" in lam.split(" | ")[2] and "\u2691" in lam.split(" | ")[1], lam
    page = report.html_page(secs, tmp_path)
    tables = re.findall(r"<table[^>]*>.*?</table>", page, re.S)
    assert "id='overview'" in tables[0] and page.index("<table") < page.index("<h2>Flags</h2>")
    winners = re.findall(r"<td class='rel win' style='background:hsl\((\d+),[^']*'>&#9733; 1.00</td>", tables[0])
    assert winners == ["120", "120"], tables[0]  # green, and marked
    # Red far below the best, written as a power of ten rather than as 0.00.
    assert "<td class='rel' style='background:hsl(0,70%,78%)'>1e-06 &#9873;</td>" in tables[0], tables[0]


def test_flags_are_grouped_by_kind_and_the_summary_has_three_lines(tmp_path):
    secs = sections(tmp_path)
    kinds = report.flags_by_kind(secs)
    assert [(kind, [(scene, m) for scene, m, _ in items]) for kind, items in kinds] == [
        ("NaN or Inf samples", [("ggx@sky@front", "env-is")]),
        ("cannot reach the integrand's peak (the lobe, or a small light)", [("lambert@sky@front", "uniform")])]
    md = report.markdown(secs)
    # Under its heading, a flag says what the heading does not: the NaN count, the figures.
    assert "### NaN or Inf samples (1)\n\n- ggx@sky@front: **env-is**: 10 samples zeroed\n" in md, md
    assert re.search(r"### cannot reach the integrand's peak \(the lobe, or a small light\) \(1\)\n\n"
                     r"- lambert@sky@front: \*\*uniform\*\*: at 256 spp relMSE 1\.56e\+03, median pixel at 0\.05", md), md
    assert report.summary_lines(secs) == [
        "Most efficient mode of 2 scenes: mis on 1, env-is on 1.",
        "Flags: 2 (NaN or Inf samples 1; cannot reach the integrand's peak 1).",
        "References: 0 of 0 agree with their long mis checks; mis costs 1.00x env-is per sample (median)."]


def test_the_html_renders_inline_code(tmp_path):
    page = report.html_page(sections(tmp_path), tmp_path)
    assert "BRDF <code>ggx.brdf</code> (alpha=0.3), environment <code>sky</code>" in page
    body = re.sub(r"<img [^>]*>", "", page)
    assert "`" not in body, [line for line in body.splitlines() if "`" in line]
    assert report.inline("a `x<y` and **b**") == "a <code>x&lt;y</code> and <b>b</b>"


def test_mis_variants_are_held_against_the_best_single_technique(tmp_path):
    # ggx: mis 2x better than env-is, mis+per-pixel 4x; brdf-is 4x worse than env-is. lambert: env-is best,
    # mis 4x worse, mis+per-pixel 1.05x worse (within 10%).
    rows = scene_rows("ggx@sky@front", "mis+per-pixel", {"mis": 2.0, "env-is": 4.0, "brdf-is": 16.0})
    rows += scene_rows("lambert@sky@front", "env-is", {"mis": 4.0, "mis+per-pixel": 1.05, "brdf-is": 8.0})
    secs = [report.scene_section(scene, r, tmp_path, "plots", "sheets")
            for scene, r in pipeline_data.by_scene(rows).items()]
    md = report.markdown(secs)
    table = md[md.index("## MIS over the best single technique"):].split("\n\n")[1].splitlines()
    assert table[0] == "| scene | mis | mis+per-pixel |", table
    ggx = next(line for line in table if "ggx" in line).split(" | ")
    lam = next(line for line in table if "lambert" in line).split(" | ")
    assert ggx[1:] == ["2.00", "4.00 |"], ggx
    assert lam[1:] == ["0.25", "0.95 |"], lam
    assert "mis+per-pixel: within 10% of the best single technique on 2 of 2 scenes; worst 0.95 (lambert@sky@front)." in md
    assert "mis: within 10% of the best single technique on 1 of 2 scenes; worst 0.25 (lambert@sky@front)." in md
    assert "id='mis'" in report.html_page(secs, tmp_path)

"""The pipeline's report (report.md, report.html and a three-line summary.txt). It
opens with one table of scenes x methods (a method is a mode under a sampler:
`mis` under random, `mis+sobol`), each cell the method's efficiency relative
to the scene's best (colour-coded in the HTML, the winner marked), then the flags
grouped by kind, then a table of scenes x methods of convergence slopes; then per
scene: the time each method needs to reach relMSE 1e-2 and 1e-3, its convergence
slope, the efficiency ranking, the cost per sample of mis over env-is and of each
sampler over random, the reference's own check, and flags for a method that
produces NaN, that is biased, or that cannot reach the BRDF's lobe. The markdown
links the plots and contact sheets; the HTML embeds them (data: URIs), so it
stands alone.

Rules (docs/pipeline.md states them for users):
- seconds: a render's samples times its mode's least cost per sample over all
  its renders, ladder and equal-time (modelled_seconds in the CSV; the raw
  render_seconds are milliseconds of noise at small sizes, and go back and forth).
- time to a target: log-log interpolation of relMSE against those seconds over
  all of a mode's renders; beyond the last render, extrapolated along the slope
  of its last three ladder rungs when that slope is falling (marked ~).
- convergence slope: the least-squares slope of log relMSE over log seconds over
  all of a method's renders (-1 for independent samples; steeper for a QMC
  sampler on a smooth integrand; near 0 at a bias floor).
- efficiency: 1 / (relMSE x seconds), the median over the mode's
  equal-time renders (the ladder's when there are none); ranked best first.
- biased or under-sampled (random only: it needs the renderer's variance
  estimate, which a sobol render has not): over the last three rungs of the sample ladder, relMSE
  falls by less than a factor 1.5 per 4x samples while the renderer's own variance
  estimate falls by more than 2.5x, and relMSE exceeds twice that estimate; when
  the render holds less light than the reference, the flag says by how much (a
  light reached too rarely, e.g. the sun through a near-mirror lobe's tail).
- reference check: the reference is flagged when fewer than 97.5% of object
  pixels of a long mis render lie within 4 standard errors of it.
- cannot reach the integrand's peak: at the largest rung relMSE > 0.1 and the
  median per-pixel luminance ratio to the reference, plain or weighted by the
  reference's luminance, is below 0.8 (most pixels, or most of the light, miss
  the peak's energy, the rare hits are fireflies: uniform and env-is on a
  near-delta lobe, uniform and brdf-is on a small bright light).
"""
import argparse
import base64
import html
import math
import re
import statistics
from pathlib import Path

import numpy as np

from pipeline_data import (SAMPLERS, budget_kind, by_scene, convergence_slope, cost_per_sample, load_json,
                           method_of, method_order, object_mask, read_exr, read_rows)

TARGETS = [1e-2, 1e-3]


def ladder(rows):
    return sorted((r for r in rows if budget_kind(r["budget"]) == "spp"), key=lambda r: r["spp"])


def finite_positive(x):
    return isinstance(x, float) and math.isfinite(x) and x > 0


def exact_or_positive(x):
    """An error that can be used: finite and >= 0 (0 is exact, e.g. under a black map)."""
    return isinstance(x, float) and math.isfinite(x) and x >= 0


def time_to(rows, target):
    """(seconds, how) for relMSE to reach target; how is '', '<=', '~' or 'never'."""
    pts = sorted(((r["modelled_seconds"], r["relmse"]) for r in rows
                  if finite_positive(r["modelled_seconds"]) and exact_or_positive(r["relmse"])))
    if not pts:
        return math.nan, "never"
    if pts[0][1] <= target:
        return pts[0][0], "<="
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if e1 == 0:  # exact from here on: log-log interpolation has no meaning, t1 bounds it
            return t1, "<="
        if e1 <= target < e0:
            f = math.log(target / e0) / math.log(e1 / e0)
            return math.exp(math.log(t0) + f * math.log(t1 / t0)), ""
    rungs = [r for r in ladder(rows) if finite_positive(r["relmse"]) and finite_positive(r["modelled_seconds"])][-3:]
    if len(rungs) >= 2:
        slope = (math.log(rungs[-1]["relmse"] / rungs[0]["relmse"]) /
                 math.log(rungs[-1]["modelled_seconds"] / rungs[0]["modelled_seconds"]))
        if slope < -0.1:
            t_end, e_end = pts[-1]
            return t_end * (target / e_end) ** (1.0 / slope), "~"
    return math.nan, "never"


def efficiency(rows):
    timed = [r for r in rows if budget_kind(r["budget"]) == "time"] or ladder(rows)
    # relMSE 0 (exact, e.g. every mode under a black map) is infinitely efficient.
    values = sorted(1.0 / (r["relmse"] * r["modelled_seconds"]) if r["relmse"] > 0 else math.inf for r in timed
                    if exact_or_positive(r["relmse"]) and finite_positive(r["modelled_seconds"]))
    return values[len(values) // 2] if values else math.nan


def rank_of(mode, eff):
    """1 + how many modes are strictly more efficient (tied modes share a rank)."""
    return str(1 + sum(e > eff[mode] for e in eff.values() if not math.isnan(e)))


def nan_samples(rows):
    """Samples zeroed for NaN or Inf over all of a mode's renders."""
    return sum(r["nan_count"] for r in rows if math.isfinite(r["nan_count"]))


def flags(mode, rows):
    out = []
    nans = nan_samples(rows)
    if nans > 0:
        out.append(f"NaN: {nans:.0f} samples zeroed")
    if mode == "directional":
        # Deterministic (one light, no sampling): every render must equal the reference
        # up to float summation over passes.
        worst = max((r["relmse"] for r in rows if math.isfinite(r["relmse"])), default=0.0)
        if worst > 1e-6:  # passes averaged in float32 differ in the last bits
            out.append(f"differs from its reference (relMSE up to {worst:.3g}): not deterministic")
        return out
    rungs = [r for r in ladder(rows) if finite_positive(r["relmse"])]
    if len(rungs) >= 3:
        a, b = rungs[-3], rungs[-1]
        per4 = math.log(4.0) / math.log(b["spp"] / a["spp"])  # per 4x samples
        err_drop = (a["relmse"] / b["relmse"]) ** per4
        var_drop = (a["rel_variance"] / b["rel_variance"]) ** per4 if finite_positive(b["rel_variance"]) else math.inf
        if err_drop < 1.5 and var_drop > 2.5 and b["relmse"] > 2 * b["rel_variance"]:
            # Both a bias and a light the mode's samples reach too rarely (its variance
            # estimate cannot see what it never sampled) give this floor; the second one
            # renders less light than the reference.
            missing = 1.0 - b["energy_ratio"]
            cause = (f"; it renders {100 * missing:.2g}% less light than the reference: a light its samples "
                     "reach too rarely (a small bright one in the lobe's tail) does this, and so can a bias"
                     if math.isfinite(missing) and missing > 0 else "")
            out.append(f"biased or under-sampled: relMSE {b['relmse']:.3g} stops falling (x{err_drop:.2f} per 4x spp) "
                       f"while the variance estimate {b['rel_variance']:.3g} falls (x{var_drop:.2f}){cause}")
    if rungs:
        top = rungs[-1]
        # Most pixels too dark (a lobe missed), or most of the light (a small bright light
        # missed where it shines): light_median_ratio weighs each pixel by its reference light.
        dark = [f"{what} at {top[key]:.2f} of the reference"
                for key, what in (("median_ratio", "median pixel"), ("light_median_ratio", "light-weighted median"))
                if math.isfinite(top.get(key, math.nan)) and top[key] < 0.8]
        if top["relmse"] > 0.1 and dark:
            out.append(f"cannot reach the integrand's peak (the lobe, or a small light): at {top['spp']:.0f} spp "
                       f"relMSE {top['relmse']:.3g}, {', '.join(dark)}")
    return out


Z_LIMIT = 4.0  # standard errors, per pixel and channel (a 4-sigma band: 6e-5 two-sided under a normal law)


def reference_agreement(scene_dir):
    """Fraction of object pixels where the long mis render is within Z_LIMIT of its
    own standard error (plus 1e-3 relative, for float summation) of the reference."""
    ref, _ = read_exr(scene_dir / "ref.exr")
    check, _ = read_exr(scene_dir / "ref-check.exr")
    var, _ = read_exr(scene_dir / "ref-check.variance.exr")
    mask = object_mask(ref)
    if not mask.any():
        return 1.0
    d = np.abs(check[mask][:, :3].astype(np.float64) - ref[mask][:, :3])
    bound = Z_LIMIT * np.sqrt(var[mask][:, :3]) + 1e-3 * np.abs(ref[mask][:, :3])
    return float(np.mean(np.all(d <= bound, axis=1)))


def fmt_time(value):
    seconds, how = value
    if how == "never":
        return "never"
    return f"{how}{seconds:.3g} s"


def fmt_slope(slope):
    return "-" if math.isnan(slope) else f"{slope:.2f}"


def scene_section(scene, rows, scenes_dir, plots, sheets):
    # A "mode" here is a method: the mode under random (its plain name), MODE+SAMPLER otherwise.
    modes = sorted({method_of(r) for r in rows}, key=method_order)
    per_mode = {m: [r for r in rows if method_of(r) == m] for m in modes}
    mode_flags = {m: flags(m, per_mode[m]) for m in modes}
    eff = {m: efficiency(per_mode[m]) for m in modes}
    slope = {m: convergence_slope(per_mode[m]) for m in modes}
    ranked = sorted((m for m in modes if not math.isnan(eff[m])), key=lambda m: -eff[m])
    table = [["method"] + [f"time to relMSE {t:g}" for t in TARGETS] + [
        "slope log relMSE / log s", "efficiency 1/(relMSE s)", "rank", "least s per M samples", "NaN/Inf samples",
        "flags"]]
    for m in modes:
        cps = cost_per_sample(per_mode[m])
        table.append([m] + [fmt_time(time_to(per_mode[m], t)) for t in TARGETS] +
                     [fmt_slope(slope[m]), f"{eff[m]:.3g}", rank_of(m, eff) if m in ranked else "-", f"{cps * 1e6:.3g}",
                      f"{nan_samples(per_mode[m]):.0f}", "; ".join(mode_flags[m]) or "-"])
    notes = []
    mis_over_env_is = math.nan
    if "mis" in modes and "env-is" in modes:
        mis_over_env_is = cost_per_sample(per_mode["mis"]) / cost_per_sample(per_mode["env-is"])
        notes.append(f"Cost per sample of mis over env-is: {mis_over_env_is:.2f}x.")
    for sampler in SAMPLERS[1:]:
        over = [f"{m} {cost_per_sample(per_mode[f'{m}+{sampler}']) / cost_per_sample(per_mode[m]):.2f}x"
                for m in modes if f"{m}+{sampler}" in per_mode]
        if over:
            notes.append(f"Cost per sample of {sampler} over random: {', '.join(over)}.")
    exact = [m for m in ranked if math.isinf(eff[m])]
    if len(exact) > 1:
        notes.append(f"Exact (relMSE 0 at equal time): {', '.join(exact)}; no ranking among them.")
    elif ranked:
        best = ranked[0]
        notes.append(f"Most efficient: {best}" + (f"; mis at {eff['mis'] / eff[best]:.2f} of it."
                                                   if "mis" in eff and best != "mis" and math.isfinite(eff["mis"])
                                                   else "."))
    check = Path(scenes_dir) / scene / "ref-check.json"
    reference_flags = []
    if check.exists():
        c = load_json(check)
        agree = reference_agreement(Path(scenes_dir) / scene)
        relmse = c["overall"]["relmse"]
        notes.append(f"Reference against a long mis render: relMSE {'n/a' if relmse is None else f'{relmse:.3g}'}, "
                     f"{100 * agree:.1f}% of object pixels within {Z_LIMIT:g} of its standard errors.")
        if agree < 0.975:
            reference_flags.append(("reference", f"only {100 * agree:.1f}% of pixels agree with the long mis render"))
    first = rows[0]
    what = (f"BRDF `{first['brdf']}` ({first['parameters'] or 'defaults'}), environment `{first['environment']}`, "
            f"view `{first['view']}`, theta {first['theta']:g}, phi {first['phi']:g}; renderer {first['renderer']}.")
    return {"scene": scene, "what": what, "table": table, "notes": notes,
            "plot": f"{plots}/{scene}.png", "sheet": f"{sheets}/{scene}.png",
            "flags": reference_flags + [(m, f) for m in modes for f in mode_flags[m]],
            "modes": modes, "efficiency": eff, "slope": slope, "checked": check.exists(), "ranked": ranked,
            "mis_over_env_is": mis_over_env_is}


# Flag kinds, in the order the report lists them: (heading, how its flag texts begin,
# whether that beginning, up to its first ': ', is the heading again and is left out
# under it).
FLAG_KINDS = [("NaN or Inf samples", "NaN:", True), ("not deterministic", "differs from its reference", False),
              ("biased or under-sampled", "biased or under-sampled", True),
              ("cannot reach the integrand's peak (the lobe, or a small light)", "cannot reach the integrand's peak",
               True),
              ("reference disagrees with its mis check", "only ", False)]
REFERENCE_KIND = FLAG_KINDS[-1][0]


def flag_kind(mode, text):
    """(kind, the text less what the kind's heading says)."""
    for kind, start, repeats in FLAG_KINDS:
        if text.startswith(start) and (mode == "reference") == (kind == REFERENCE_KIND):
            return kind, text.split(": ", 1)[1] if repeats and ": " in text else text
    raise ValueError(f"report.py: a flag of no known kind: {text}")


def flags_by_kind(sections):
    """[(kind, [(scene, mode, detail), ...]), ...] in FLAG_KINDS order, kinds with none left out."""
    flagged = [(*flag_kind(m, f), s["scene"], m) for s in sections for m, f in s["flags"]]
    return [(kind, [(scene, m, detail) for k, detail, scene, m in flagged if k == kind])
            for kind, _, _ in FLAG_KINDS if any(k == kind for k, *_ in flagged)]


def all_modes(sections):
    return sorted({m for s in sections for m in s["modes"]}, key=method_order)


def winner(section):
    """The scene's most efficient mode, 'exact' when several tie at relMSE 0, None without any."""
    ranked, eff = section["ranked"], section["efficiency"]
    if not ranked:
        return None
    return "exact" if sum(math.isinf(eff[m]) for m in ranked) > 1 else ranked[0]


def relative_efficiency(section, mode):
    """The mode's efficiency over the scene's best (1 for the best, and for each of several exact modes)."""
    eff = section["efficiency"].get(mode, math.nan)
    best = section["efficiency"][section["ranked"][0]] if section["ranked"] else math.nan
    if math.isnan(eff) or math.isnan(best):
        return math.nan
    if math.isinf(best):
        return 1.0 if math.isinf(eff) else 0.0
    return eff / best


def overview_cells(sections):
    """Per scene, per mode of all_modes: (text, relative efficiency, is the winner, is flagged)."""
    modes = all_modes(sections)
    table = []
    for s in sections:
        flagged = {m for m, _ in s["flags"]}
        win = winner(s)
        cells = []
        for m in modes:
            rel = relative_efficiency(s, m)
            exact = math.isinf(s["efficiency"].get(m, math.nan))
            text = "-" if math.isnan(rel) else ("exact" if exact else f"{rel:.2f}" if rel >= 0.01 else f"{rel:.1g}")
            cells.append((text, rel, m == win or (win == "exact" and exact), m in flagged))
        table.append((s["scene"], cells))
    return modes, table


SINGLE_TECHNIQUES = ("env-is", "brdf-is")


def mis_variants(sections):
    """The mis modes of the run (mis and its variants mis+ALLOCATION+HEURISTIC), in all_modes order."""
    return [m for m in all_modes(sections) if m == "mis" or m.startswith("mis+")]


def mis_over_best_single(section, mode):
    """The mis variant's efficiency over the scene's better single technique (env-is, brdf-is); NaN
    without one, or where the best single technique is exact (a black map)."""
    eff = section["efficiency"]
    singles = [eff[m] for m in SINGLE_TECHNIQUES if m in eff and not math.isnan(eff[m])]
    if mode not in eff or math.isnan(eff[mode]) or not singles or math.isinf(max(singles)):
        return math.nan
    return eff[mode] / max(singles)


def mis_table(sections):
    """(variants, [(scene, [ratio per variant])], [summary line per variant]) for the MIS table."""
    variants = mis_variants(sections)
    if not variants or not any(m in s["efficiency"] for s in sections for m in SINGLE_TECHNIQUES):
        return variants, [], []
    rows = [(s["scene"], [mis_over_best_single(s, v) for v in variants]) for s in sections]
    summary = []
    for i, v in enumerate(variants):
        ratios = [(r[i], scene) for scene, r in rows if not math.isnan(r[i])]
        if not ratios:
            continue
        worst = min(ratios)
        summary.append(f"{v}: within 10% of the best single technique on {sum(r >= 0.9 for r, _ in ratios)} of "
                       f"{len(ratios)} scenes; worst {worst[0]:.2f} ({worst[1]}).")
    return variants, rows, summary


MIS_CAPTION = ("Each cell: the mis variant's efficiency over the scene's more efficient single technique "
               "(env-is or brdf-is), both from this run; 1.00 is as good as the better technique alone, "
               "above 1 better than either. Variants: mis+ALLOCATION+HEURISTIC (docs/mis.md).")


SLOPES_CAPTION = ("Each cell: the least-squares slope of log relMSE over log seconds over all of the method's "
                  "renders, ladder and equal-time: -1 for independent samples, steeper where a low-discrepancy "
                  "sampler pays off (a smooth integrand), near 0 at a bias floor.")


def slope_cells(sections):
    """(methods, [(scene, [slope text per method]), ...])."""
    modes = all_modes(sections)
    return modes, [(s["scene"], [fmt_slope(s["slope"].get(m, math.nan)) for m in modes]) for s in sections]


OVERVIEW_CAPTION = ("Each cell: the mode's efficiency, 1 / (relMSE x seconds) over its equal-time renders, "
                    "relative to the scene's most efficient mode (1.00, marked \u2605); \u2691: the mode is "
                    "flagged below. Seconds are a render's samples times the mode's least cost per sample "
                    "over its renders, ladder and equal-time, as a minimum of repeats (the robust time axis "
                    "of every plot and time here; the raw clock is `render_seconds` in results.csv).")
TIME_AXIS_CAPTION = ("x: seconds = samples x the mode's least cost per sample over its renders "
                     "(a minimum of repeats: robust to the clock's noise; raw seconds in results.csv); "
                     "line: the sample ladder, hollow squares: the equal-time renders.")


def summary_lines(sections):
    """Three lines: who won how many scenes, the flags by kind, the references' checks."""
    wins = {}
    for s in sections:
        w = winner(s)
        if w is not None:
            wins[w] = wins.get(w, 0) + 1
    n = len(sections)
    won = ", ".join(f"{m} on {k}" for m, k in sorted(wins.items(), key=lambda kv: -kv[1])) or "none ranked"
    kinds = flags_by_kind(sections)
    count = sum(len(items) for _, items in kinds)
    counts = "; ".join(f"{kind.split(' (')[0]} {len(items)}" for kind, items in kinds)  # headings less their notes
    flag_line = (f"Flags: {count} ({counts})."
                 if count else "Flags: none.")
    checked = sum(s["checked"] for s in sections)
    bad_refs = sum(len(items) for kind, items in kinds if kind == REFERENCE_KIND)
    ratios = sorted(s["mis_over_env_is"] for s in sections if math.isfinite(s["mis_over_env_is"]))
    cost = f"; mis costs {statistics.median(ratios):.2f}x env-is per sample (median)" if ratios else ""
    return [f"Most efficient mode of {n} scene{'s' if n != 1 else ''}: {won}.", flag_line,
            f"References: {checked - bad_refs} of {checked} agree with their long mis checks{cost}."]


def markdown(sections):
    lines = ["# Pipeline report", ""]
    modes, table = overview_cells(sections)
    lines.append("| scene | " + " | ".join(modes) + " |")
    lines.append("|---|" + "---|" * len(modes))
    for scene, cells in table:
        lines.append(f"| [{scene}](#{scene}) | " + " | ".join(
            (f"**\u2605 {text}**" if win else text) + (" \u2691" if flagged else "")
            for text, _, win, flagged in cells) + " |")
    lines += ["", OVERVIEW_CAPTION, ""] + summary_lines(sections)
    variants, rows, summary = mis_table(sections)
    if rows:
        lines += ["", "## MIS over the best single technique", "", "| scene | " + " | ".join(variants) + " |",
                  "|---|" + "---|" * len(variants)]
        lines += [f"| {scene} | " + " | ".join("-" if math.isnan(r) else f"{r:.2f}" for r in ratios) + " |"
                  for scene, ratios in rows]
        lines += ["", MIS_CAPTION, ""] + summary
    lines += ["", "## Flags"]
    kinds = flags_by_kind(sections)
    for kind, items in kinds:
        lines += ["", f"### {kind} ({len(items)})", ""] + [f"- {scene}: **{m}**: {f}" for scene, m, f in items]
    if not kinds:
        lines += ["", "None."]
    modes, slopes = slope_cells(sections)
    lines += ["", "## Convergence slopes", "", "| scene | " + " | ".join(modes) + " |", "|---|" + "---|" * len(modes)]
    lines += [f"| [{scene}](#{scene}) | " + " | ".join(cells) + " |" for scene, cells in slopes]
    lines += ["", SLOPES_CAPTION]
    for s in sections:
        lines += ["", f"## {s['scene']}", "", s["what"], ""]
        lines.append("| " + " | ".join(s["table"][0]) + " |")
        lines.append("|" + "---|" * len(s["table"][0]))
        lines += ["| " + " | ".join(row) + " |" for row in s["table"][1:]]
        lines += [""] + s["notes"] + ["", f"![relMSE against time]({s['plot']})", "", TIME_AXIS_CAPTION, "",
                                      f"![equal-time contact sheet]({s['sheet']})"]
    return "\n".join(lines) + "\n"


def inline(text):
    """Markdown's inline code and bold of a report line, as HTML (the rest escaped)."""
    out = html.escape(text, quote=False)
    out = re.sub(r"`([^`]+)`", r"<code>\1</code>", out)
    return re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", out)


def cell_colour(rel):
    """Green at the scene's best, through yellow, to red at a hundredth of it and below (log scale)."""
    if math.isnan(rel):
        return "#eee"
    hue = 120 * (1 - min(1.0, -math.log10(max(rel, 1e-300)) / 2))
    return f"hsl({hue:.0f},70%,78%)"


def data_uri(path):
    """A PNG as a data: URI, so report.html stands alone (it can be mailed or moved
    without its folder); a missing image stays a link and shows as missing."""
    path = Path(path)
    if not path.is_file():
        return str(path)
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def html_page(sections, base):
    e = html.escape
    out = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>Pipeline report</title>",
           "<style>body{font-family:sans-serif;max-width:70em;margin:auto}table{border-collapse:collapse}"
           "td,th{border:1px solid #999;padding:2px 6px}.flag{color:#b00}td.rel{text-align:right}"
           "td.win{font-weight:bold;outline:2px solid #060}code{background:#f2f2f2;padding:0 2px}"
           ".caption{font-size:90%;color:#444}</style></head><body>",
           "<h1>Pipeline report</h1>"]
    modes, table = overview_cells(sections)
    out.append("<table id='overview'><tr><th>scene</th>" + "".join(f"<th>{e(m)}</th>" for m in modes) + "</tr>")
    for scene, cells in table:
        out.append(f"<tr><td><a href='#{e(scene)}'>{e(scene)}</a></td>" + "".join(
            f"<td class='rel{' win' if win else ''}' style='background:{cell_colour(rel)}'>"
            f"{'&#9733; ' if win else ''}{e(text)}{' &#9873;' if flagged else ''}</td>"
            for text, rel, win, flagged in cells) + "</tr>")
    out.append(f"</table><p class='caption'>{inline(OVERVIEW_CAPTION)}</p>")
    variants, rows, summary = mis_table(sections)
    if rows:
        out.append("<h2>MIS over the best single technique</h2><table id='mis'><tr><th>scene</th>" +
                   "".join(f"<th>{e(v)}</th>" for v in variants) + "</tr>")
        out += [f"<tr><td>{e(scene)}</td>" + "".join(
            f"<td class='rel'>{'-' if math.isnan(r) else f'{r:.2f}'}</td>" for r in ratios) + "</tr>"
            for scene, ratios in rows]
        out.append(f"</table><p class='caption'>{inline(MIS_CAPTION)}</p>" +
                   "".join(f"<p>{e(line)}</p>" for line in summary))
    out.append("<p id='summary'>" + "<br>".join(inline(line) for line in summary_lines(sections)) + "</p>")
    out.append("<h2>Flags</h2>")
    kinds = flags_by_kind(sections)
    for kind, items in kinds:
        out.append(f"<h3>{e(kind)} ({len(items)})</h3><ul>")
        out += [f"<li class='flag'><a href='#{e(scene)}'>{e(scene)}</a>: <b>{e(m)}</b>: {inline(f)}</li>"
                for scene, m, f in items]
        out.append("</ul>")
    if not kinds:
        out.append("<p>None.</p>")
    modes, slopes = slope_cells(sections)
    out.append("<h2>Convergence slopes</h2><table id='slopes'><tr><th>scene</th>" +
               "".join(f"<th>{e(m)}</th>" for m in modes) + "</tr>")
    out += [f"<tr><td><a href='#{e(scene)}'>{e(scene)}</a></td>" + "".join(f"<td class='rel'>{c}</td>" for c in cells) +
            "</tr>" for scene, cells in slopes]
    out.append(f"</table><p class='caption'>{inline(SLOPES_CAPTION)}</p>")
    for s in sections:
        out.append(f"<h2 id='{e(s['scene'])}'>{e(s['scene'])}</h2><p>{inline(s['what'])}</p><table>")
        out.append("<tr>" + "".join(f"<th>{e(c)}</th>" for c in s["table"][0]) + "</tr>")
        out += ["<tr>" + "".join(f"<td>{inline(c)}</td>" for c in row) + "</tr>" for row in s["table"][1:]]
        out.append("</table>" + "".join(f"<p>{inline(n)}</p>" for n in s["notes"]))
        out.append(f"<img src='{e(data_uri(base / s['plot']))}' alt='relMSE against time' title='{e(s['plot'])}'><br>"
                   f"<span class='caption'>{inline(TIME_AXIS_CAPTION)}</span><br>"
                   f"<img src='{e(data_uri(base / s['sheet']))}' alt='equal-time contact sheet' "
                   f"title='{e(s['sheet'])}'>")
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def write_atomically(path, text):
    tmp = Path(str(path) + ".tmp")
    tmp.write_text(text)
    tmp.rename(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv")
    parser.add_argument("--scenes-dir", required=True)
    parser.add_argument("--plots", required=True, help="the plots' folder, relative to the report")
    parser.add_argument("--sheets", required=True, help="the contact sheets' folder, relative to the report")
    parser.add_argument("--md", required=True)
    parser.add_argument("--html", required=True)
    parser.add_argument("--summary", required=True, help="the three-line summary (text)")
    args = parser.parse_args()
    sections = [scene_section(scene, rows, args.scenes_dir, args.plots, args.sheets)
                for scene, rows in by_scene(read_rows(args.csv)).items()]
    write_atomically(args.md, markdown(sections))
    # The images are embedded in the HTML (its paths are relative to the report's folder).
    write_atomically(args.html, html_page(sections, Path(args.html).parent))
    write_atomically(args.summary, "\n".join(summary_lines(sections)) + "\n")


if __name__ == "__main__":
    main()

"""Checks a smoke run of Makefile.pipeline: every output is there, the CSV has one
row per render and agrees with the files, and the error of every Monte Carlo
mode falls as its sample budget grows, and with the samples each render's time bought."""
import argparse
import math
import sys
from pathlib import Path

from pipeline_data import MONTE_CARLO_MODES, by_scene, log_log_slope, method_of, read_rows


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("out")
    parser.add_argument("--modes", required=True, help="the methods: MODE under random, MODE+SAMPLER")
    parser.add_argument("--spp", required=True)
    parser.add_argument("--times", required=True)
    args = parser.parse_args()
    out = Path(args.out)
    modes, spp, times = args.modes.split(), [int(x) for x in args.spp.split()], args.times.split()
    problems = []
    rows = read_rows(out / "results.csv")
    scenes = by_scene(rows)
    for scene, srows in scenes.items():
        for name in [f"plots/{scene}.png", f"sheets/{scene}.png"]:
            if not (out / name).is_file() or (out / name).stat().st_size == 0:
                problems.append(f"{name} missing")
        budgets = {(method_of(r), r["budget"]) for r in srows}
        want = {(m, f"spp{n}") for m in modes for n in spp} | {(m, "t" + t.replace(".", "p")) for m in modes for t in times}
        if budgets != want or len(srows) != len(want):
            problems.append(f"{scene}: rows {sorted(budgets)} instead of {sorted(want)}")
        for r in srows:
            if not Path(r["file"]).is_file():
                problems.append(f"{scene}: {r['file']} missing")
            if r["budget"].startswith("spp") and r["spp"] != int(r["budget"][3:]):
                problems.append(f"{scene}: {r['file']} has {r['spp']} spp")
            if r["nan_count"] != 0 or not math.isfinite(r["relmse"]):
                problems.append(f"{scene}: {r['file']}: NaN")
        for m in modes:
            if m.partition("+")[0] not in MONTE_CARLO_MODES:
                continue
            ladder = sorted((r for r in srows if method_of(r) == m and r["budget"].startswith("spp")),
                            key=lambda r: r["spp"])
            first, last = ladder[0], ladder[-1]
            # Expected ratio spp_last / spp_first; a quarter of it is a loose but failing bound.
            if not last["relmse"] * (last["spp"] / first["spp"]) / 4 < first["relmse"]:
                problems.append(f"{scene}: {m}: relMSE {first['relmse']:.3g} at {first['spp']:.0f} spp -> "
                                f"{last['relmse']:.3g} at {last['spp']:.0f} spp does not fall as 1/spp")
            # And with time: over all its renders, ladder and equal-time budgets, the error falls with the
            # samples each render's time bought (log-log slope below -1/2; an unbiased mode's is -1). Render
            # seconds themselves are not compared: a loaded machine reorders millisecond renders, and then
            # an equal-time render buys fewer samples than a large rung.
            timed = [r for r in srows if method_of(r) == m and r["relmse"] > 0]
            slope = log_log_slope([r["spp"] for r in timed], [r["relmse"] for r in timed])
            if not slope < -0.5:
                problems.append(f"{scene}: {m}: relMSE does not fall with the samples its time bought "
                                f"(log-log slope {slope:.3g} over {len(timed)} renders, ladder and equal-time)")
    summary = (out / "summary.txt").read_text().splitlines() if (out / "summary.txt").exists() else []
    if len(summary) != 3:
        problems.append(f"summary.txt: {len(summary)} lines instead of 3")
    for name in ["report.md", "report.html"]:
        text = (out / name).read_text() if (out / name).exists() else ""
        for scene in scenes:
            if scene not in text:
                problems.append(f"{name}: no section for {scene}")
    if problems:
        print("\n".join(f"check_smoke.py: {out}: {p}" for p in problems), file=sys.stderr)
        sys.exit(1)
    print(f"check_smoke.py: {out}: {len(rows)} renders in {len(scenes)} scenes, all outputs consistent")


if __name__ == "__main__":
    main()

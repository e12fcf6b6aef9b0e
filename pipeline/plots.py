"""Log-log plots of relMSE against seconds, one PNG per scene with a line per method
(a mode under a sampler: the mode's colour, dashed under sobol; the sample-budget ladder) and hollow markers for the equal-time renders. The
seconds are the robust axis (modelled_seconds: a render's samples times its mode's
least cost per sample over its renders), so a line never runs back in time the way
millisecond renders' clock readings do on a loaded machine."""
import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from pipeline_data import budget_kind, by_scene, method_of, method_order, read_rows  # noqa: E402

COLOURS = {"uniform": "tab:gray", "env-is": "tab:blue", "brdf-is": "tab:orange", "mis": "tab:green"}


def plot_scene(scene, rows, out):
    fig, ax = plt.subplots(figsize=(6, 4.2), dpi=100)
    for method in sorted({method_of(r) for r in rows}, key=method_order):
        mine = [r for r in rows if method_of(r) == method]
        colour = COLOURS.get(mine[0]["mode"])
        line = "o-" if mine[0]["sampler"] in ("random", "none") else "o--"
        ladder = sorted((r for r in mine if budget_kind(r["budget"]) == "spp"),
                        key=lambda r: r["spp"])  # rungs in budget order: tiny renders' times are noisy
        timed = [r for r in mine if budget_kind(r["budget"]) == "time"]
        ok = [r for r in ladder if r["relmse"] > 0 and r["modelled_seconds"] > 0]
        if ok:
            ax.plot([r["modelled_seconds"] for r in ok], [r["relmse"] for r in ok], line, color=colour, label=method)
        ok = [r for r in timed if r["relmse"] > 0 and r["modelled_seconds"] > 0]
        if ok:
            ax.plot([r["modelled_seconds"] for r in ok], [r["relmse"] for r in ok], "s", mfc="none", color=colour)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("seconds (samples x the mode's least cost per sample)")
    ax.set_ylabel("relMSE vs reference")
    ax.set_title(scene, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    fig.tight_layout()
    tmp = out.with_name(out.name + ".tmp.png")
    fig.savefig(tmp)
    plt.close(fig)
    tmp.rename(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("csv")
    parser.add_argument("out_dir")
    args = parser.parse_args()
    for scene, rows in by_scene(read_rows(args.csv)).items():
        plot_scene(scene, rows, Path(args.out_dir) / f"{scene}.png")


if __name__ == "__main__":
    main()

"""An equal-time contact sheet of one scene: the methods' PNGs (a mode under a
sampler) side by side (ImageMagick montage), each with its relMSE written under it."""
import argparse
import subprocess
from pathlib import Path

from pipeline_data import method_of, read_rows

FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"  # fonts-dejavu-core


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--csv", required=True)
    parser.add_argument("--scene", required=True)
    parser.add_argument("--budget", required=True, help="the render budget shown, e.g. t0p5")
    parser.add_argument("--seconds", required=True, help="that budget in seconds, for the title")
    parser.add_argument("--modes", required=True, help="the methods: MODE under random, MODE+SAMPLER")
    parser.add_argument("--scenes-dir", required=True)
    parser.add_argument("-o", "--output", required=True)
    args = parser.parse_args()
    rows = {(method_of(r), r["budget"]): r for r in read_rows(args.csv) if r["scene"] == args.scene}
    # ImageMagick's default font (helvetica) is not installed on Debian: name a shipped one.
    command = ["montage", "-font", FONT, "-background", "#303030", "-fill", "white", "-pointsize", "11"]
    for mode in args.modes.split():
        row = rows.get((mode, args.budget))
        if row is None:
            raise SystemExit(f"contact_sheet.py: {args.csv}: no {mode} render at {args.budget} for {args.scene}")
        label = f"{mode}\\nrelMSE {row['relmse']:.3g}\\n{row['spp']:.0f} spp, {row['render_seconds']:.2f} s"
        command += ["-label", label, str(Path(args.scenes_dir) / args.scene / f"{mode}-{args.budget}.png")]
    out = Path(args.output)
    tmp = out.with_name(out.name + ".tmp.png")
    # Tiles at least 160 pixels wide (nearest-neighbour: small renders stay readable, pixels stay pixels).
    command += ["-tile", "x1", "-filter", "point", "-geometry", "160x160<+4+4", "-title", f"{args.scene}, equal time ({args.seconds} s)",
                str(tmp)]
    subprocess.run(command, check=True)
    tmp.rename(out)


if __name__ == "__main__":
    main()

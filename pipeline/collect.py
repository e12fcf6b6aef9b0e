"""Collects every render of the pipeline into one CSV row each: what was rendered
(from the EXR's metadata), its cost (brdf-render --stats), its error against the
scene's reference (imgdiff's JSON), and two diagnostics computed here against the
reference: the relative variance the renderer itself estimates (what relMSE should
be if the mode is unbiased), the median per-pixel luminance ratio (a mode that
cannot reach a lobe renders most pixels too dark), that median weighted by the
reference's light (a mode that cannot reach a small bright light renders the
pixels it lights too dark) and the ratio of total luminance (a mode that reaches
some light too rarely renders less of it). Each row's modelled_seconds is the time
axis of the plots and the report: its samples times its mode's least cost per
sample over the scene's renders of that mode (render_seconds keeps the raw clock)."""
import argparse
import csv
import math
from pathlib import Path

import numpy as np

from pipeline_data import (COLUMNS, by_scene, load_json, luminance, modelled_seconds, object_mask, read_exr,
                           split_method)


def weighted_median(values, weights):
    """The value below which half of the weight lies."""
    order = np.argsort(values)
    cumulative = np.cumsum(weights[order])
    return float(values[order][np.searchsorted(cumulative, 0.5 * cumulative[-1])])


def reference_of(scene_dir, cache):
    if scene_dir not in cache:
        cache[scene_dir] = read_exr(scene_dir / "ref.exr")[0]
    return cache[scene_dir]


def row_for(exr_path, refs):
    exr_path = Path(exr_path)
    base = exr_path.with_suffix("")
    scene_dir = exr_path.parent
    image, attrs = read_exr(exr_path)
    # A sobol render has no variance image (brdf-render refuses --variance there: a
    # scrambled sequence's sample spread is not its error): its rel_variance is NaN.
    variance_path = base.with_name(base.name + ".variance.exr")
    variance = read_exr(variance_path)[0] if variance_path.exists() else None
    diff = load_json(base.with_name(base.name + ".json"))
    stats = load_json(base.with_name(base.name + ".stats.json"))[0]
    ref = reference_of(scene_dir, refs)
    mask = object_mask(ref) & object_mask(image)
    y = ref[mask][:, :3].astype(np.float64)
    rel_variance = (float(np.mean(variance[mask][:, :3] / (y * y + 0.01)))
                    if mask.any() and variance is not None else math.nan)
    ly, lx = luminance(y), luminance(image[mask][:, :3].astype(np.float64))
    lit = ly > 1e-6 * max(float(ly.max()) if ly.size else 0.0, 1e-30)
    median_ratio = float(np.median(lx[lit] / ly[lit])) if lit.any() else math.nan
    # The same ratio's median weighted by the reference's light: where the light is. A small
    # bright sun lights part of the object; a mode that misses it there keeps the plain
    # median near 1 (the pixels the sun does not reach are right) but not this one.
    light_median_ratio = weighted_median(lx[lit] / ly[lit], ly[lit]) if lit.any() else math.nan
    # Light it renders against the reference's (an estimator that never reaches a small
    # bright light through a lobe's tail renders less, however low its variance estimate).
    energy_ratio = float(lx.sum() / ly.sum()) if ly.sum() > 0 else math.nan
    method, _, budget = base.name.rpartition("-")
    mode, sampler, named = split_method(method)
    # The sampler the render used, as its metadata says (none for a mode that takes none).
    used = attrs.get("brdfibl:sampler", "none")
    material, env, view = (scene_dir.name.split("@") + ["", ""])[:3]
    relmse = diff["overall"]["relmse"]
    return {
        "scene": scene_dir.name, "material": material, "brdf": Path(attrs["brdfibl:brdf"]).name,
        "parameters": attrs.get("brdfibl:parameters", ""), "environment": env, "view": view,
        "theta": attrs["brdfibl:theta"], "phi": attrs["brdfibl:phi"], "mode": mode,
        "sampler": used, "budget": budget, "spp": attrs["brdfibl:spp"], "passes": attrs["brdfibl:passes"],
        "render_seconds": attrs["brdfibl:renderSeconds"], "total_seconds": attrs["brdfibl:totalSeconds"],
        "object_samples": stats["object_samples"], "mse": diff["overall"]["mse"],
        "relmse": "nan" if relmse is None else relmse, "nan_count": attrs["brdfibl:nanCount"],
        "rel_variance": f"{rel_variance:.9g}", "median_ratio": f"{median_ratio:.9g}",
        "light_median_ratio": f"{light_median_ratio:.9g}", "energy_ratio": f"{energy_ratio:.9g}",
        "renderer": attrs["brdfibl:glRenderer"], "file": str(exr_path),
    } if names_its_metadata(mode, attrs) and (used == sampler or (used == "none" and not named)) else None


def names_its_metadata(mode, attrs):
    """Whether a render's file name mode (a mode, or mis+ALLOCATION+HEURISTIC, Makefile.pipeline's
    MODES words) is what its metadata says it rendered."""
    base, *words = mode.split("+")
    if base != attrs["brdfibl:mode"]:
        return False
    for w in words:
        if w in ("balance", "power", "optimal"):
            ok = attrs.get("brdfibl:misHeuristic") == w
        elif w in ("auto", "per-pixel"):
            ok = attrs.get("brdfibl:misAllocation") == w
        else:
            ok = attrs.get("brdfibl:misAllocation") == "fixed" and \
                math.isclose(float(attrs.get("brdfibl:misEnvFraction", "nan")), float(w.replace("p", ".")))
        if not ok:
            return False
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("renders", nargs="+", help="the renders' EXR files")
    parser.add_argument("--out", required=True)
    parser.add_argument("--scenes-dir", required=True)
    args = parser.parse_args()
    refs = {}
    rows = []
    for path in args.renders:
        row = row_for(path, refs)
        if row is None:
            raise SystemExit(f"collect.py: {path}: its metadata names another mode or sampler than its file name")
        rows.append(row)
    for scene_rows in by_scene(rows).values():
        numbers = [{**r, "render_seconds": float(r["render_seconds"]), "object_samples": float(r["object_samples"])}
                   for r in scene_rows]
        for r, seconds in zip(scene_rows, modelled_seconds(numbers)):
            r["modelled_seconds"] = f"{seconds:.9g}"
    with open(args.out, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)


if __name__ == "__main__":
    main()

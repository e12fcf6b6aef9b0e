"""What the pipeline's Python steps share: the results table's columns, reading
EXR renders with their metadata, and the scene/budget naming of Makefile.pipeline."""
import csv
import json
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

COLUMNS = ["scene", "material", "brdf", "parameters", "environment", "view", "theta", "phi", "mode",
           "budget", "spp", "passes", "render_seconds", "total_seconds", "object_samples", "mse", "relmse",
           "nan_count", "rel_variance", "median_ratio", "light_median_ratio", "energy_ratio", "modelled_seconds",
           "renderer", "file"]
NUMERIC = {"theta", "phi", "spp", "passes", "render_seconds", "total_seconds", "object_samples", "mse", "relmse",
           "nan_count", "rel_variance", "median_ratio", "light_median_ratio", "energy_ratio", "modelled_seconds"}
# Modes whose estimate is unbiased by construction (all the Monte Carlo ones).
MONTE_CARLO_MODES = ["uniform", "env-is", "brdf-is", "mis"]


def read_exr(path):
    """(pixels as float32 H x W x C, metadata dict) of an image file."""
    image = oiio.ImageInput.open(str(path))
    if image is None:
        raise RuntimeError(f"{path}: {oiio.geterror()}")
    spec = image.spec()
    pixels = image.read_image(format=oiio.FLOAT)
    image.close()
    attrs = {a.name: a.value for a in spec.extra_attribs}
    return np.asarray(pixels, dtype=np.float32).reshape(spec.height, spec.width, spec.nchannels), attrs


def split_render_name(stem):
    """'env-is-spp16' -> ('env-is', 'spp16'); 'mis-t0.5' -> ('mis', 't0.5')."""
    mode, _, budget = stem.rpartition("-")
    return mode, budget


def budget_kind(budget):
    return "spp" if budget.startswith("spp") else "time"


def cost_per_sample(rows):
    """Render seconds per object sample of one mode of one scene: the least over all
    its renders (ladder and equal-time). A render's clock only ever adds to the mode's
    own cost (a loaded machine, a descheduled thread, a small render's fixed cost),
    so the least is the closest to it, as the minimum of repeats is; a sum was not
    robust: one 4-spp render that waited 1 s for a core outweighed the rest."""
    costs = [r["render_seconds"] / r["object_samples"] for r in rows
             if r["object_samples"] > 0 and r["render_seconds"] > 0]
    return min(costs) if costs else float("nan")


def modelled_seconds(rows):
    """Each render's time on the robust axis: its object samples times its mode's least
    cost per sample (rows of one scene; the raw seconds stay in render_seconds).
    Monotone in the samples, where a loaded machine reorders millisecond renders."""
    modes = {}
    for r in rows:
        modes.setdefault(r["mode"], []).append(r)
    cost = {m: cost_per_sample(mode_rows) for m, mode_rows in modes.items()}
    return [r["object_samples"] * cost[r["mode"]] for r in rows]


def read_rows(csv_path):
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        for key in NUMERIC:
            row[key] = float(row[key]) if row[key] not in ("", "nan") else float("nan")
    return rows


def load_json(path):
    with open(path) as f:
        return json.load(f)


def object_mask(image):
    """Object pixels of a render made with --background transparent (alpha > 0)."""
    return image[..., 3] > 0


def luminance(rgb):
    return rgb[..., 0] * 0.2126 + rgb[..., 1] * 0.7152 + rgb[..., 2] * 0.0722


def scene_parts(scene):
    material, env, view = (scene.split("@") + ["", "", ""])[:3]
    return material, env, view


def by_scene(rows):
    scenes = {}
    for row in rows:
        scenes.setdefault(row["scene"], []).append(row)
    return scenes


def relative_path(path, start):
    return str(Path(path).resolve().relative_to(Path(start).resolve()))

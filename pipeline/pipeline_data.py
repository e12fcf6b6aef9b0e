"""What the pipeline's Python steps share: the results table's columns, reading
EXR renders with their metadata, the scene/method/budget naming of Makefile.pipeline
and the log-log slope of error against time."""
import csv
import json
import math
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

COLUMNS = ["scene", "material", "brdf", "parameters", "environment", "view", "theta", "phi", "mode",
           "sampler", "budget", "spp", "passes", "render_seconds", "total_seconds", "object_samples", "mse", "relmse",
           "nan_count", "rel_variance", "median_ratio", "light_median_ratio", "energy_ratio", "modelled_seconds",
           "renderer", "file"]
NUMERIC = {"theta", "phi", "spp", "passes", "render_seconds", "total_seconds", "object_samples", "mse", "relmse",
           "nan_count", "rel_variance", "median_ratio", "light_median_ratio", "energy_ratio", "modelled_seconds"}
# Modes whose estimate is unbiased by construction (all the Monte Carlo ones).
MONTE_CARLO_MODES = ["uniform", "env-is", "brdf-is", "mis"]
# brdf-render --sampler values, the default first; "none" is the CSV's sampler of a mode that
# takes none (directional). A method is a mode under a sampler: the mode's name under the
# default sampler (file names and reports of a default run are as before), MODE+SAMPLER under
# another ("env-is+sobol"), so both samplers' renders of a scene coexist.
SAMPLERS = ["random", "sobol"]


def method_name(mode, sampler):
    return mode if sampler in (SAMPLERS[0], "none") else f"{mode}+{sampler}"


def method_of(row):
    return method_name(row["mode"], row["sampler"])


def method_order(method):
    """Sort key: the modes in MONTE_CARLO_MODES order, each mode's samplers in SAMPLERS order."""
    variant, sampler, _ = split_method(method)
    mode = variant.split("+")[0]
    rank = MONTE_CARLO_MODES.index(mode) if mode in MONTE_CARLO_MODES else len(MONTE_CARLO_MODES)
    return rank, mode, variant, SAMPLERS.index(sampler)


def log_log_slope(xs, ys):
    """Least-squares slope of log y on log x (NaN with fewer than two distinct x)."""
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    if len(set(lx)) < 2:
        return math.nan
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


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


def split_method(method):
    """'mis+per-pixel+sobol' -> ('mis+per-pixel', 'sobol', True): the mode or mis variant
    (Makefile.pipeline's MODES word), the sampler, and whether the name gives the sampler."""
    words = method.split("+")
    if len(words) > 1 and words[-1] in SAMPLERS:
        return "+".join(words[:-1]), words[-1], True
    return method, SAMPLERS[0], False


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
    """Each render's time on the robust axis: its object samples times its method's least
    cost per sample (rows of one scene; the raw seconds stay in render_seconds).
    Monotone in the samples, where a loaded machine reorders millisecond renders."""
    methods = {}
    for r in rows:
        methods.setdefault(method_of(r), []).append(r)
    cost = {m: cost_per_sample(method_rows) for m, method_rows in methods.items()}
    return [r["object_samples"] * cost[method_of(r)] for r in rows]


def convergence_slope(rows):
    """Least-squares slope of log relMSE over log modelled seconds, over all of one
    method's renders (ladder and equal-time) with both positive and finite: -1 for an
    unbiased Monte Carlo estimator, below -1 for a quasi-Monte Carlo one on a smooth
    integrand, near 0 for a bias floor."""
    pts = [(r["modelled_seconds"], r["relmse"]) for r in rows
           if all(math.isfinite(v) and v > 0 for v in (r["modelled_seconds"], r["relmse"]))]
    return log_log_slope([t for t, _ in pts], [e for _, e in pts])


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

"""Compares two render sets of tests/matrix/render_matrix.sh bit for bit: each
EXR's pixels (as stored) and metadata, timings excepted, each PNG byte for byte,
each --stats JSON but its timings. A set's own folder in a value (the BRDF's absolute
path) reads as "$SET". Prints one line per difference; exit 1 if any."""
import json
import sys
from pathlib import Path

import OpenImageIO as oiio


def timing(key):
    """The keys that hold wall-clock figures, which no two runs share."""
    k = key.lower()
    return "seconds" in k or k.endswith("per_second")


def relative(value, root):
    """A value with the set's folder (a BRDF's absolute path) replaced by $SET."""
    return value.replace(str(root), "$SET") if isinstance(value, str) else value


def read_exr(path):
    inp = oiio.ImageInput.open(str(path))
    if not inp:
        raise RuntimeError(f"{path}: {oiio.geterror()}")
    spec = inp.spec()
    pixels = inp.read_image(0, 0, 0, spec.nchannels, oiio.UNKNOWN)  # the stored type, not converted
    meta = {a.name: relative(str(a.value), path.parent.parent) for a in spec.extra_attribs if not timing(a.name)}
    meta["(size)"] = f"{spec.width}x{spec.height}x{spec.nchannels} {spec.format} {list(spec.channelnames)}"
    inp.close()
    return pixels.tobytes(), meta


def compare_exr(ref, new):
    rp, rm = read_exr(ref)
    np_, nm = read_exr(new)
    out = []
    for k in sorted(set(rm) | set(nm)):
        if rm.get(k) != nm.get(k):
            out.append(f"{new.name}: {k}: {rm.get(k)!r} -> {nm.get(k)!r}")
    if rp != np_:
        out.append(f"{new.name}: pixels differ")
    return out


def strip_timings(value, root):
    if isinstance(value, dict):
        return {k: strip_timings(v, root) for k, v in value.items() if not timing(k)}
    if isinstance(value, list):
        return [strip_timings(v, root) for v in value]
    return relative(value, root)


def main(ref_dir, new_dir):
    ref_dir, new_dir = Path(ref_dir), Path(new_dir)
    names = sorted({p.name for p in ref_dir.iterdir()} | {p.name for p in new_dir.iterdir()})
    problems = []
    for name in names:
        ref, new = ref_dir / name, new_dir / name
        if not ref.exists() or not new.exists():
            problems.append(f"{name}: only in {'the new set' if new.exists() else 'the reference'}")
        elif name.endswith(".exr"):
            problems += compare_exr(ref, new)
        elif name.endswith(".json"):
            if strip_timings(json.loads(ref.read_text()), ref_dir.parent) != strip_timings(
                    json.loads(new.read_text()), new_dir.parent):
                problems.append(f"{name}: stats differ")
        elif ref.read_bytes() != new.read_bytes():
            problems.append(f"{name}: bytes differ")
    for p in problems:
        print(p)
    print(f"compare_renders: {len(names)} files, {len(problems)} differences")
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: compare_renders.py REFERENCE_IMG_DIR NEW_IMG_DIR")
    sys.exit(main(sys.argv[1], sys.argv[2]))

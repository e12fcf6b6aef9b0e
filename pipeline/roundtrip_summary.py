"""Prints one line per environment map from imgdiff --json round-trip reports."""
import json
import sys
from pathlib import Path

print(f"{'map':<14} {'relMSE':>12} {'RMSE':>12} {'max |err|':>12}  (lat-long -> cube -> lat-long, imgdiff)")
for path in sys.argv[1:]:
    report = json.loads(Path(path).read_text())
    o = report["overall"]
    name = Path(path).name.removesuffix(".roundtrip.json")
    print(f"{name:<14} {o['relmse']:>12.4g} {o['rmse']:>12.4g} {o['max']['error']:>12.4g}")

#!/usr/bin/env python3
"""Runs README.md's Python snippet (the block after <!-- python-snippet -->) on real outputs:
the per-drop CSV of `sandpile simulate` and the store of `sandpile run`. The snippet uses the
standard library only and no reader options, so this is what a user who pastes it gets.

usage: readme_python_snippet.py SANDPILE README.md SOURCE_DIR
"""
import pathlib
import re
import subprocess
import sys
import tempfile


def main():
    sandpile, readme, source = sys.argv[1:4]
    text = pathlib.Path(readme).read_text(encoding="utf-8")
    found = re.search(r"<!-- python-snippet -->\s*```python\n(.*?)```", text, re.S)
    if not found:
        sys.exit(f"{readme}: no ```python block after <!-- python-snippet -->")
    with tempfile.TemporaryDirectory() as work:
        scene = pathlib.Path(source, "studies/scenes/pile_small.toml").read_text(encoding="utf-8")
        scene = scene.replace("grains = 30", "grains = 3\nmax_time = 0.05")
        pathlib.Path(work, "pile.toml").write_text(scene, encoding="utf-8")
        study = "[study]\nname = \"shape\"\nbase = \"pile.toml\"\n[drop]\ngrains = 2\n" \
                "max_time = 0.05\n[sweep]\n\"grain.L_over_r\" = [3, 4]\n"
        pathlib.Path(work, "study.toml").write_text(study, encoding="utf-8")
        for args in (["simulate", "pile.toml", "-q", "-o", "drops.csv"],
                     ["run", "study.toml", "--db", "results.sqlite", "-q"]):
            subprocess.run([sandpile, *args], cwd=work, check=True)
        ran = subprocess.run([sys.executable, "-c", found.group(1)], cwd=work,
                             capture_output=True, text=True)
    if ran.returncode != 0:
        sys.exit(f"README's snippet failed:\n{ran.stdout}{ran.stderr}")
    out = ran.stdout
    print(out, end="")
    for expected in ("3 drops", "shape: 2 of 2 runs done", "L/r = 3", "L/r = 4"):
        if expected not in out:
            sys.exit(f"README's snippet printed no '{expected}'")


main()

#!/usr/bin/env python3
"""Writes doc/scenes.md: every scene of prm/ with its description (the scene's header comment),
its picture (doc/images/scenes/<scene>.png, made by scripts/pictures) and the numbers its last
run produced (the summary lines topofem prints at the end, and the wall time).

  scene_gallery.py OUT.md     (run from the repository's top directory; scripts/pictures does)
"""
import glob
import json
import os
import re
import sys

MODELS = ["active fluid", "active nematic", "Stokes", "vertex model", "spring lattice", "compare"]


def header_comment(lines):
    text = []
    for line in lines:
        if not line.startswith("#"):
            break
        text.append(line[1:].strip())
    return " ".join(t for t in text if t)


def entry(lines, name):
    for line in lines:
        m = re.match(rf"\s*set {re.escape(name)}\s*=\s*(.*?)\s*(#.*)?$", line)
        if m:
            return m.group(1)
    return ""


def included_entry(lines, name, directory, depth=0):
    """An entry of the scene or, if it does not set it, of the scenes it includes (the last
    include that sets it wins, as in topofem; includes are relative to the including file)."""
    value = entry(lines, name)
    if value or depth > 8:
        return value
    for line in reversed(lines):
        m = re.match(r"\s*include\s+(\S+)", line)
        if m:
            path = os.path.normpath(os.path.join(directory, m.group(1)))
            if os.path.exists(path):
                value = included_entry(open(path).read().splitlines(), name, os.path.dirname(path), depth + 1)
                if value:
                    return value
    return ""


def resolved(lines, name, directory="prm"):
    """An entry of the scene (includes followed), else from its run's parameters.json if it ran."""
    value = included_entry(lines, name, directory)
    out = entry(lines, "Output directory")
    path = os.path.join(out, "parameters.json") if out else ""
    if not value and path and os.path.exists(path):
        value = json.load(open(path)).get(name, {}).get("value", "")
    return value


def run_summary(scene):
    """The summary lines of the run's stdout: after the last progress line, before 'finished'."""
    path = os.path.join("output", f"{scene}.stdout.txt")
    if not os.path.exists(path):
        return [], None
    lines = open(path, errors="replace").read().splitlines()
    finished = next((i for i in range(len(lines) - 1, -1, -1) if lines[i].startswith("TopoFEM: finished")), None)
    if finished is None:
        return [], None
    start = finished
    while start > 0 and lines[start - 1].startswith("  ") and not re.match(r"\s+(step|iteration|cycle)\b",
                                                                            lines[start - 1], re.I):
        start -= 1
    seconds = None
    wall = os.path.join("output", f"{scene}.seconds")
    if os.path.exists(wall):
        seconds = int(open(wall).read())
    return [l.strip() for l in lines[start:finished]][-6:], seconds


def previous_summaries(page):
    """Per scene, the 'Last run' block of the page as it stands: a scene whose output is not
    here (a fresh checkout, or only some scenes rerun) keeps the numbers of its last run."""
    if not os.path.exists(page):
        return {}
    blocks, scene, block = {}, None, None
    for line in open(page).read().splitlines():
        m = re.match(r"### `prm/(.+)\.prm`", line)
        if m:
            scene, block = m.group(1), None
        elif scene and line.startswith("Last run"):
            block = [line]
        elif block is not None:
            block.append(line)
            if line == "```" and block.count("```") == 2:
                blocks[scene], block = block + [""], None
    return blocks


def main():
    out = sys.argv[1]
    kept = previous_summaries(out)
    scenes = sorted(glob.glob("prm/*.prm"))
    by_model = {}
    for prm in scenes:
        lines = open(prm).read().splitlines()
        model = resolved(lines, "Model") or "(scenes that have not run)"
        by_model.setdefault(model, []).append((prm, lines))
    md = ["# Scenes", "",
          "Every scene in `prm/` with what it shows, a picture of its result and the numbers its run",
          "produced. Run one with `scripts/run prm/<scene>.prm`; outputs go to `output/<scene>/`",
          "(open the `.pvd` in ParaView). This page and its pictures are regenerated from the actual",
          "outputs by `scripts/pictures` (one command; it runs the scenes whose output is out of date).",
          "The numbers are those of the last regeneration (Release build, 2 cores); the tests of",
          "`tests/` assert the theory, these pictures show the scenes.", ""]
    for model in MODELS + sorted(set(by_model) - set(MODELS)):
        if model not in by_model:
            continue
        md += [f"## {model[0].upper() + model[1:]}", ""]
        for prm, lines in by_model[model]:
            scene = os.path.splitext(os.path.basename(prm))[0]
            dim = resolved(lines, "Dimension")
            md += [f"### `{prm}`" + (f" ({dim}D)" if dim else ""), "", header_comment(lines), ""]
            for image in (f"images/scenes/{scene}.png", f"images/scenes/{scene}_rendered.png"):
                if os.path.exists(os.path.join(os.path.dirname(out), image)):
                    md += [f"![{os.path.splitext(os.path.basename(image))[0]}]({image})", ""]
            summary, seconds = run_summary(scene)
            if summary:
                md += ["Last run" + (f" ({seconds} s wall):" if seconds is not None else ":"), "", "```"]
                md += summary + ["```", ""]
            elif scene in kept:
                md += kept[scene]
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(md).rstrip() + "\n")
    os.replace(tmp, out)


if __name__ == "__main__":
    main()

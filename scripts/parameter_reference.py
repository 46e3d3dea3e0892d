#!/usr/bin/env python3
"""doc/parameters.md, the parameter reference, from `topofem --print-parameters`.

Usage: scripts/parameter_reference.py [TOPOFEM] [--check]
  TOPOFEM  the executable (default build/topofem)
  --check  compare with doc/parameters.md instead of writing it; exit 1 with
           the first differing line if it is out of date (test core_parameter_reference)
"""
import difflib
import os
import subprocess
import sys

top = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
target = os.path.join(top, "doc", "parameters.md")


def sections(text):
    """(section path, [(name, default, documentation lines, allowed)]) in file order."""
    path, comment, result = [], [], {}
    order = []

    def entries():
        key = " / ".join(path)
        if key not in result:
            result[key] = []
            order.append(key)
        return result[key]

    for raw in text.splitlines():
        line = raw.strip()
        if line.startswith("#"):
            comment.append(line[1:].strip())
        elif line.startswith("subsection "):
            path.append(line[len("subsection "):].strip())
            entries()  # listed even if it only holds subsections
            comment = []
        elif line == "end":
            path.pop()
            comment = []
        elif line.startswith("set "):
            name, _, default = line[4:].partition("=")
            allowed = [c for c in comment if c.startswith("Allowed:")]
            # The allowed-values text may wrap over several comment lines.
            if allowed:
                i = comment.index(allowed[0])
                allowed_text = " ".join(comment[i:])[len("Allowed:"):].strip()
                doc = comment[:i]
            else:
                allowed_text, doc = "", comment
            entries().append((name.strip(), default.strip(), doc, allowed_text))
            comment = []
    return [(k, result[k]) for k in order]


def markdown(text):
    out = [
        "# Parameter reference",
        "",
        "Every parameter of `topofem`, with its default, the values it allows and its documentation,",
        "grouped by section (a scene file names only the ones it changes). Generated from",
        "`topofem --print-parameters` by `scripts/parameter_reference.py`: do not edit by hand; the",
        "test `core_parameter_reference` fails when this page and the executable disagree.",
        "`topofem --print-parameters 'Active fluid/Physics'` prints one section in `.prm` form.",
        "",
        "## Sections",
        "",
    ]
    parsed = sections(text)
    anchor = lambda key: key.lower().replace(" / ", "--").replace(" ", "-").replace("/", "")
    for key, _ in parsed:
        depth = key.count(" / ")
        out.append("  " * depth + f"- [{key.split(' / ')[-1] if key else 'Top level'}](#{anchor(key) or 'top-level'})")
    for key, entries in parsed:
        out += ["", f"## {key or 'Top level'}", ""]
        if key:
            out += [f"`subsection {'` → `subsection '.join(key.split(' / '))}`", ""]
        if not entries:
            out.append("(subsections only)")
        for name, default, doc, allowed in entries:
            out.append(f"- **`{name}`** = `{default}`" if default else f"- **`{name}`** (empty by default)")
            if doc:
                out.append("  " + " ".join(doc))
            if allowed:
                out.append(f"  *Allowed:* `{allowed}`")
    return "\n".join(out) + "\n"


def main():
    args = [a for a in sys.argv[1:] if a != "--check"]
    exe = args[0] if args else os.path.join(top, "build", "topofem")
    text = subprocess.run([exe, "--print-parameters"], check=True, capture_output=True, text=True).stdout
    page = markdown(text)
    if "--check" in sys.argv:
        current = open(target).read() if os.path.exists(target) else ""
        if current == page:
            print(f"{target} is up to date ({page.count(chr(10) + '- **')} parameters)")
            return 0
        diff = list(difflib.unified_diff(current.splitlines(), page.splitlines(), "doc/parameters.md", "generated", n=1))
        print("\n".join(diff[:40]))
        print(f"{target} is out of date: run scripts/parameter_reference.py")
        return 1
    with open(target, "w") as f:
        f.write(page)
    print(f"wrote {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

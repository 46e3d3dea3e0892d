#!/usr/bin/env python3
"""Black-box fuzzing of every model's parameter parsing through `topofem --validate`.

  mutate_scenes.py TOPOFEM [--seconds S] [--seed N] [--out DIR]

Takes the scenes of prm/ and tests/, replaces one or two entry values (or a whole line) by a
hostile value (empty, negative, huge, NaN, wrong type, broken lists and expressions, very
long, non-ASCII, binary) and runs `topofem --validate` on the mutant. A mutant may be accepted
(exit 0) or refused (exit 1 with a 'topofem: error:' line that names the file); anything else
(another exit code, a signal, a hang, an exit 1 without that message) is a failure: the mutant
is kept in OUT/failures/ with the output. Deterministic for a seed. Prints counts per outcome.
"""
import argparse
import glob
import os
import random
import re
import subprocess
import sys
import time

HOSTILE = ["", " ", "-1", "0", "-0", "1e400", "-1e400", "nan", "inf", "-inf", "1e-400", "abc", "1,", ",",
           ",,,", "1,2,3,4,5,6,7,8", "0 1", "0: ", ":", ": :", ";", ";;", "1;2", "x y z", "0 1 q",
           "99999999999999999999", "-99999999999999999999", "2147483648", "4294967296", "0x10", "1/0",
           "sqrt(-1)", "log(0)", "(", ")", "((", "x+", "x*/y", "pi pi", "sin(", "true false", "yes",
           "all", "none", "-", "--", "#", "\\", "\"", "'", "$", "{", "}", "[", "]", "é", "∞",
           "\x00", "\x7f", "a" * 5000, "1" * 400, "1:" * 50, "spiral", "aster 0", "spiral 0 0",
           "vortex nan nan", "0: cylinder", "0: sphere", "1: cylinder 0 0 1", "0 1", "0 1 w",
           "0 0 x", "4: initial", "1: angle", "1: expression", "0: tangent 2", "ls", "../../../etc/passwd",
           "/nonexistent/file.msh", "/dev/null", "/", "."]

SET = re.compile(r"^(\s*set\s+[^=]+=)(.*)$")


def mutate(lines, rng):
    out = list(lines)
    sets = [i for i, l in enumerate(out) if SET.match(l)]
    kind = rng.random()
    if sets and kind < 0.8:
        for i in rng.sample(sets, min(len(sets), rng.choice([1, 1, 2]))):
            head = SET.match(out[i]).group(1)
            out[i] = f"{head} {rng.choice(HOSTILE)}"
    elif kind < 0.9 and out:
        # Structure: drop, duplicate or swap a line (unbalanced subsections, repeated entries).
        i = rng.randrange(len(out))
        op = rng.choice(["drop", "dup", "swap", "end", "sub"])
        if op == "drop":
            del out[i]
        elif op == "dup":
            out.insert(i, out[i])
        elif op == "swap" and len(out) > 1:
            j = rng.randrange(len(out))
            out[i], out[j] = out[j], out[i]
        elif op == "end":
            out.insert(i, "end")
        else:
            out.insert(i, "subsection " + rng.choice(["Mesh", "Active fluid", "Nowhere", ""]))
    else:
        # Bytes: truncate the file or flip a byte.
        text = "\n".join(out)
        if text:
            j = rng.randrange(len(text))
            text = text[:j] if rng.random() < 0.5 else text[:j] + chr(rng.randrange(1, 256)) + text[j + 1:]
        out = text.split("\n")
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("topofem")
    parser.add_argument("--seconds", type=float, default=300)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "results"))
    a = parser.parse_args()
    top = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    scenes = sorted(glob.glob(os.path.join(top, "prm", "*.prm")) + glob.glob(os.path.join(top, "tests", "*", "*.prm")))
    rng = random.Random(a.seed)
    failures = os.path.join(a.out, "failures")
    os.makedirs(failures, exist_ok=True)
    counts = {"accepted": 0, "refused": 0, "failed": 0}
    start, n = time.time(), 0
    while time.time() - start < a.seconds:
        scene = rng.choice(scenes)
        lines = open(scene, errors="replace").read().split("\n")
        mutant = mutate(lines, rng)
        # Next to the original, so that its includes and relative file names resolve.
        path = os.path.join(os.path.dirname(scene), f".fuzz_{os.getpid()}.prm")
        with open(path, "w", errors="surrogateescape") as f:
            f.write("\n".join(mutant))
        try:
            r = subprocess.run([a.topofem, "--validate", path], capture_output=True, timeout=30,
                               errors="replace", text=True)
            code, output = r.returncode, r.stdout + r.stderr
        except subprocess.TimeoutExpired:
            code, output = "timeout", ""
        finally:
            os.remove(path)
        n += 1
        if code == 0:
            counts["accepted"] += 1
        elif code == 1 and "topofem: error:" in output:
            counts["refused"] += 1
        else:
            counts["failed"] += 1
            name = os.path.join(failures, f"{n:05d}_{os.path.basename(scene)}")
            with open(name, "w", errors="surrogateescape") as f:
                f.write("\n".join(mutant))
            with open(name + ".out", "w") as f:
                f.write(f"exit {code}\n{output}")
            print(f"FAILURE (exit {code}) from {os.path.relpath(scene, top)}: {name}\n  {output.strip()[-300:]}")
    print(f"{n} mutants in {time.time() - start:.0f} s: " + ", ".join(f"{v} {k}" for k, v in counts.items()))
    return 1 if counts["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Inputs found by benchmarks/fuzz (tests/core/fuzz_regressions/<target>/<case>), each fed to
topofem through a scene that names it: every case must be a located refusal, i.e. exit code 1
(not a signal, not an abort, not a hang), a message "topofem: error:" naming the scene's line
and entry and the data file, and nothing written to the output directory.

A case is in the fuzz harness's input layout (benchmarks/fuzz/fuzz_reader.h): an optional first
line "#choice" (the file's format), then the file, several files cut at lines "----8<----".
Usage: fuzz_regressions.py TOPOFEM WORK_DIRECTORY
"""
import pathlib
import shutil
import subprocess
import sys

CUT = b"----8<----\n"

# target -> (choices, default): as in the harness of that target.
CHOICES = {
    "meshfree_text": ["csv", "json"],
    "meshfree_vtk": ["vtp", "pvtp", "vtu", "pvtu"],
    "polarity_file": ["2.csv", "3.csv", "2.vtp", "3.vtp", "2.vtu", "3.vtu", "2.pvd", "3.pvd"],
    "vertex_tissue": ["txt", "msh", "dual.msh", "off", "dual.off", "obj", "ply", "stl"],
    "vertex_checkpoint": [],
    "spring_lattice": ["topospam", "msh", "off", "obj", "ply", "stl"],
}


def split_input(data, choices):
    choice = choices[0] if choices else ""
    if choices and data.startswith(b"#"):
        end = data.find(b"\n")
        name = data[1:] if end < 0 else data[1:end]
        choice = choices[len(name) % len(choices)]
        for c in choices:
            if c.encode() == name:
                choice = c
        data = b"" if end < 0 else data[end + 1:]
    return choice, data.split(CUT)


def scene(target, choice, parts, case):
    """Writes the case's files into `case` (a directory); returns (scene text, data file, entry)."""
    def write(name, data):
        (case / name).write_bytes(data)
        return str(case / name)

    part = lambda k: parts[k] if k < len(parts) else b""
    if target.startswith("meshfree"):
        file = write("frame." + choice, parts[0])
        if len(parts) > 1:
            write("piece.vtu" if choice == "pvtu" else "piece.vtp", parts[1])
        return ("set Model = compare\nsubsection Compare\n  subsection Meshfree\n"
                f"    set File = {file}\n    set Time = 0\n  end\nend\n"), file, "Compare/Meshfree/File"
    if target == "polarity_file":
        file = write("polarity" + choice[1:], parts[0])
        if len(parts) > 1:
            write("frame.vtu", parts[1])
        return (f"set Model = active fluid\nset Dimension = {choice[0]}\nsubsection Active fluid\n"
                f"  subsection Initial polarity\n    set File = {file}\n  end\nend\n"), file, \
            "Active fluid/Initial polarity/File"
    if target in ("vertex_tissue", "vertex_checkpoint"):
        if target == "vertex_checkpoint":
            source, file, dual = "checkpoint", write("checkpoint.txt", parts[0]), "false"
        else:
            dual = "true" if choice.startswith("dual.") else "false"
            extension = choice[5:] if dual == "true" else choice
            file = write("tissue." + extension, parts[0])
            source = "TopoSPAM file" if choice == "txt" else "mesh file"
        return ("set Model = vertex model\nset Dimension = 3\nsubsection Vertex model\n  subsection Initial tissue\n"
                f"    set Source = {source}\n    set File name = {file}\n    set Dual of mesh = {dual}\n"
                "  end\nend\n"), file, "Vertex model/Initial tissue/File name"
    if target == "spring_lattice":
        if choice == "topospam":
            for k, name in enumerate(["nodes_initial.csv", "springs.csv", "nodes_final_topospam.csv"]):
                write(name, part(k))
            return ("set Model = spring lattice\nset Dimension = 3\nsubsection Spring lattice\n"
                    "  subsection Lattice\n    set Shape = topospam\n    subsection TopoSPAM\n"
                    f"      set Directory = {case}\n    end\n  end\nend\n"), f"{case}/", "Spring lattice/Lattice/Shape"
        file = write("surface." + choice, parts[0])
        return ("set Model = spring lattice\nset Dimension = 3\nsubsection Spring lattice\n"
                "  subsection Lattice\n    set Shape = file\n    subsection File\n"
                f"      set File name = {file}\n    end\n  end\nend\n"), file, "Spring lattice/Lattice/File/File name"
    raise SystemExit(f"fuzz_regressions.py: no scene for target '{target}'")


def main():
    topofem, work = sys.argv[1], pathlib.Path(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    failures = cases = 0
    for target_dir in sorted(pathlib.Path(__file__).with_name("fuzz_regressions").iterdir()):
        if not target_dir.is_dir() or target_dir.name == "pending":
            continue  # pending/: inputs whose reader is not fixed yet (see its README.md)
        for kept in sorted(target_dir.iterdir()):
            if kept.name.startswith(".") or kept.suffix == ".md":
                continue
            cases += 1
            name = f"{target_dir.name}_{kept.name}"
            case = work / name
            case.mkdir()
            choice, parts = split_input(kept.read_bytes(), CHOICES[target_dir.name])
            text, data_file, entry = scene(target_dir.name, choice, parts, case)
            prm = work / f"{name}.prm"
            output = work / f"out_{name}"
            prm.write_text(f"set Output directory = {output}\n" + text)
            try:
                run = subprocess.run([topofem, str(prm)], capture_output=True, timeout=120)
                code, message = run.returncode, (run.stdout + run.stderr).decode(errors="replace")
            except subprocess.TimeoutExpired:
                code, message = None, "(no answer within 120 s)"
            problems = []
            if code != 1:
                problems.append(f"exit code {code} (a refusal exits with 1; a negative code is a signal)")
            for pattern in ("topofem: error:", f"{prm.name}:", f"'{entry}'", data_file):
                if pattern not in message:
                    problems.append(f"the message lacks '{pattern}'")
            for bad in ("AddressSanitizer", "runtime error:", "terminate called", "Aborted"):
                if bad in message:
                    problems.append(f"the output has '{bad}'")
            if output.exists():
                problems.append("wrote into its output directory")
            if problems:
                failures += 1
                print(f"FAIL {name}: " + "; ".join(problems) + "\n" + message)
            else:
                print(f"ok   {name}: {message.strip()[:300]}")
    print(f"{cases - failures} of {cases} kept fuzz inputs refused with a located message")
    return 1 if failures or cases == 0 else 0


if __name__ == "__main__":
    sys.exit(main())

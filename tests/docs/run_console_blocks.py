"""Runs every command of the docs' console blocks and fails on the first one that fails.

    /usr/bin/python3 tests/docs/run_console_blocks.py --sightline build/app/sightline --root . [FILE.md ...]

Without files: README.md and docs/*.md under --root. In a fenced block opened with ```console,
every line starting with "$ " is a command (a line ending in a backslash continues on the next);
every other line (output, comments) is ignored. Blocks opened any other way (```sh for long
benchmarks and commands needing ../shared/meshes or MPI, ```python, ```cpp, ...) are not run.

How the commands run: one at a time with bash (`bash -e -o pipefail -c`), from the repository
root, in the order they appear. `sightline` is the built command: the directory of --sightline
comes first on PATH. Outputs go to $OUT: each file gets a fresh temporary folder (deleted at the
end), exported as OUT, so the commands of one file can use what its earlier commands wrote there
and no command writes into the source tree. The docs therefore say `--out $OUT/...`,
`--bsp $OUT/scene.bsp` (without it, `--method bsp` writes its cache next to the scene) and so on.
To catch a command that writes into the tree anyway, the files under data/ are listed before and
after: a file added or changed there fails the run too.

A command that exits non-zero (or runs longer than --timeout seconds) fails the test, naming the
file, the line and the command, with its output. Exit status: 0 when every command ran, 1 when one
failed, 2 when the arguments are wrong (a missing file, a block never closed).
"""

import argparse
import os
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def console_commands(path):
    """(line number, command) of every "$ " line of the ```console blocks in `path`."""
    commands = []
    fence = None  # the opening fence of the block we are in ("```" or "~~~" run), or None
    in_console = False
    pending = None  # (line number, text so far) of a command continued with a backslash
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        stripped = line.strip()
        if fence is None:
            if stripped.startswith("```") or stripped.startswith("~~~"):
                marker = stripped[:3]
                run = len(stripped) - len(stripped.lstrip(marker[0]))
                fence = marker[0] * run
                in_console = stripped[run:].strip().split(" ")[0] == "console"
            continue
        if stripped.startswith(fence) and stripped.strip(fence[0]) == "":
            if pending is not None:
                raise SystemExit(f"{path}:{pending[0]}: the command's last line ends in a backslash")
            fence, in_console = None, False
            continue
        if not in_console:
            continue
        if pending is not None:
            start, text = pending
            text += "\n" + line
            pending = (start, text) if line.endswith("\\") else None
            if pending is None:
                commands.append((start, text))
            continue
        if line.startswith("$ "):
            text = line[2:]
            if text.endswith("\\"):
                pending = (number, text)
            else:
                commands.append((number, text))
    if fence is not None:
        raise SystemExit(f"{path}: a fenced block is never closed")
    return commands


def data_files(root):
    """path -> (size, mtime) of every file under root/data."""
    listing = {}
    for path in (root / "data").rglob("*"):
        if path.is_file():
            status = path.stat()
            listing[str(path.relative_to(root))] = (status.st_size, status.st_mtime_ns)
    return listing


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sightline", required=True, help="the built sightline command")
    parser.add_argument("--root", required=True, help="the repository root (commands run there)")
    parser.add_argument("--timeout", type=float, default=300.0, help="seconds one command may take")
    parser.add_argument("files", nargs="*", help="Markdown files (default: README.md and docs/*.md)")
    args = parser.parse_args()

    root = Path(args.root).resolve()
    sightline = Path(args.sightline).resolve()
    if not os.access(sightline, os.X_OK):
        print(f"run_console_blocks: {sightline}: not an executable", file=sys.stderr)
        return 2
    files = [Path(f).resolve() for f in args.files] or [root / "README.md", *sorted((root / "docs").glob("*.md"))]

    environment = dict(os.environ)
    environment["PATH"] = f"{sightline.parent}{os.pathsep}{environment.get('PATH', '')}"
    before = data_files(root)
    started = time.monotonic()
    total = 0
    for path in files:
        name = path.relative_to(root) if path.is_relative_to(root) else path
        if not path.is_file():
            print(f"run_console_blocks: {name}: no such file", file=sys.stderr)
            return 2
        commands = console_commands(path)
        with tempfile.TemporaryDirectory(prefix="sightline_docs.") as out:
            environment["OUT"] = out
            for number, command in commands:
                t0 = time.monotonic()
                try:
                    done = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", command], cwd=root, env=environment,
                                          stdin=subprocess.DEVNULL, capture_output=True, text=True,
                                          timeout=args.timeout)
                    status = done.returncode
                    output = done.stdout + done.stderr
                except subprocess.TimeoutExpired as e:
                    status = f"timed out after {args.timeout:.0f} s"
                    output = (e.stdout or b"").decode(errors="replace") + (e.stderr or b"").decode(errors="replace")
                seconds = time.monotonic() - t0
                if status != 0:
                    print(f"{name}:{number}: FAILED ({'exit ' + str(status) if isinstance(status, int) else status}): "
                          f"$ {command}", file=sys.stderr)
                    print(output.rstrip(), file=sys.stderr)
                    return 1
                print(f"{name}:{number}: ok ({seconds:.2f} s): $ {command}")
                total += 1
    after = data_files(root)
    changed = sorted(p for p in after if before.get(p) != after[p])
    if changed:
        print("the docs' commands wrote into the source tree (use $OUT): " + ", ".join(shlex.quote(p) for p in changed),
              file=sys.stderr)
        return 1
    print(f"{total} commands from {len(files)} files ran in {time.monotonic() - started:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

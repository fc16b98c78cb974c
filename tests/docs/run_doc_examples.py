#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""The docs as tests: every code example of README.md, doc/*.md and doc/*.rst runs as written.

Usage: run_doc_examples.py REPO BUILD [--list] [--only FILE ...]

The convention (doc/CONTRIBUTING.md, "Examples in the docs are tests"):
- Markdown: fenced blocks with a language. ```sh (or bash, shell) runs in bash, ```lammps runs
  through $LMP, ```python through Debian's /usr/bin/python3 (or $DOC_TEST_PYTHON), ```text (or
  none, output) is never run. A fenced block without a language or
  an indented (4-space) code block is an error: say what it is.
- reStructuredText: ``.. code-block:: LAMMPS`` runs through $LMP, ``.. code-block:: bash`` (or
  sh, console) in bash, ``.. code-block:: none`` (or text) and ``.. parsed-literal::`` never.
- The default is RUN. A marker on the lines just before a block changes that; in Markdown an
  HTML comment ``<!-- doc-test: WHAT -->``, in rst a comment ``.. doc-test: WHAT``; several
  separated by ";":
    skip REASON          not run (a syntax line, a command that sets up the machine, ...);
                         the reason is required
    skip-file REASON     (Markdown, anywhere in the file) no block of the file is run: for a
                         generated page whose commands are run elsewhere (doc/benchmarks.md)
    syntax-only          LAMMPS: run with -skiprun (every command is executed, runs end at once)
    after FILE           LAMMPS: the block runs after the commands of FILE (relative to the
                         repository: e.g. a box with atoms for a snippet of a doc page)
    lmp-args ARGS        sh: every $LMP of the block gets ARGS appended (e.g. -var t_strike 0.02
                         to shorten a scene)
- Each file's blocks run in order in one fresh copy of the repository's files (tracked, or
  untracked and not ignored by git; so a block may use the files an earlier block of the same
  page wrote), with `build` there a link to
  BUILD, after `source BUILD/lammps.env` (LMP, LAMMPS_PLUGIN_PATH, LAMMPS_POTENTIALS,
  cement-build on PATH, the Python module).
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

RUN_LANGS = {"sh": "sh", "bash": "sh", "shell": "sh", "console": "sh", "lammps": "lammps",
             "python": "python"}
TEXT_LANGS = {"text", "none", "output", "log"}
TIMEOUT = 300    # seconds per block
FAILING_OUTPUT = r"^(ERROR|Open of file .* failed|WARNING: Bond cement: .* will not hold)"


class Block:
    def __init__(self, path, line, lang, code, markers):
        self.path, self.line, self.lang, self.code, self.markers = path, line, lang, code, markers

    def where(self):
        return f"{self.path}:{self.line}"


def parse_markers(texts):
    markers = {}
    for text in texts:
        for item in text.split(";"):
            item = item.strip()
            if not item:
                continue
            word, _, rest = item.partition(" ")
            markers[word] = rest.strip()
    return markers


def markdown_blocks(path, text, errors):
    lines = text.split("\n")
    blocks, pending, i, prev_blank, in_list = [], [], 0, True, False
    while i < len(lines):
        line = lines[i]
        m = re.match(r"^<!--\s*doc-test:(.*?)-->\s*$", line.strip())
        if m:
            pending.append(m.group(1))
            i += 1
            continue
        fence = re.match(r"^(\s*)(```+|~~~+)\s*([^\s`]*)", line)
        if fence:
            indent, mark, lang = fence.group(1), fence.group(2), fence.group(3).lower()
            start, body, i = i + 1, [], i + 1
            while i < len(lines) and not lines[i].strip().startswith(mark):
                body.append(lines[i][len(indent):] if lines[i].startswith(indent) else lines[i])
                i += 1
            i += 1
            if not lang:
                errors.append(f"{path}:{start}: a fenced code block needs a language "
                              f"(sh, lammps, or text for output)")
            else:
                blocks.append(Block(path, start, lang, "\n".join(body) + "\n",
                                    parse_markers(pending)))
            pending, prev_blank = [], False
            continue
        if re.match(r"^\s*([-*+]|\d+\.)\s", line):
            in_list = True
        elif line.strip() and not line.startswith(" "):
            in_list = False
        if prev_blank and line.startswith("    ") and line.strip() and not in_list:
            errors.append(f"{path}:{i + 1}: an indented code block: write it as a fenced block "
                          f"with a language (```sh, ```lammps or ```text)")
            while i < len(lines) and (lines[i].startswith("    ") or not lines[i].strip()):
                i += 1
            pending = []
            continue
        if line.strip():
            pending = [] if not line.strip().startswith("<!--") else pending
        prev_blank = not line.strip()
        i += 1
    return blocks


def rst_blocks(path, text, errors):
    lines = text.split("\n")
    blocks, pending, i = [], [], 0
    while i < len(lines):
        line = lines[i]
        m = re.match(r"^\s*\.\.\s+doc-test:(.*)$", line)
        if m:
            pending.append(m.group(1))
            i += 1
            continue
        d = re.match(r"^(\s*)\.\.\s+(code-block|code|sourcecode)::\s*(\S*)", line)
        p = re.match(r"^(\s*)\.\.\s+parsed-literal::", line)
        if d or p:
            indent = len((d or p).group(1))
            lang = d.group(3).lower() if d else "text"
            start, i, body = i + 1, i + 1, []
            # options (":linenos:") then the indented body
            while i < len(lines) and re.match(r"^\s+:\w", lines[i]):
                i += 1
            while i < len(lines) and (not lines[i].strip() or
                                      len(lines[i]) - len(lines[i].lstrip()) > indent):
                body.append(lines[i])
                i += 1
            while body and not body[-1].strip():
                body.pop()
            while body and not body[0].strip():
                body.pop(0)
            cut = min((len(b) - len(b.lstrip()) for b in body if b.strip()), default=0)
            code = "\n".join(b[cut:] for b in body) + "\n"
            if not lang:
                errors.append(f"{path}:{start}: a code-block needs a language (LAMMPS, bash, none)")
            else:
                blocks.append(Block(path, start, lang, code, parse_markers(pending)))
            pending = []
            continue
        if line.strip():
            pending = []
        i += 1
    return blocks


def doc_files(repo):
    files = [os.path.join(repo, "README.md")]
    doc = os.path.join(repo, "doc")
    for name in sorted(os.listdir(doc)):
        if name.endswith(".md") or name.endswith(".rst"):
            files.append(os.path.join(doc, name))
    return [f for f in files if os.path.isfile(f)]


def copy_repo(repo, dest):
    """the repository's files (tracked, and untracked ones git does not ignore: a page and the
    input it names may be new), else the tree without build folders"""
    try:
        out = subprocess.run(["git", "-C", repo, "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], check=True,
                             capture_output=True).stdout.decode().split("\0")
        for rel in filter(None, out):
            src = os.path.join(repo, rel)
            if not os.path.isfile(src):
                continue
            os.makedirs(os.path.dirname(os.path.join(dest, rel)), exist_ok=True)
            shutil.copy2(src, os.path.join(dest, rel))
    except (subprocess.CalledProcessError, FileNotFoundError):
        shutil.copytree(repo, dest, dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns("build*", ".git", "out"))


def run_block(block, repo, build, work):
    env_file = os.path.join(build, "lammps.env")
    m = block.markers
    if block.lang == "lammps":
        script = ""
        if "after" in m:
            with open(os.path.join(repo, m["after"])) as f:
                script = f.read() + "\n"
        script += block.code
        infile = os.path.join(work, f"doc_example_{block.line}.in")
        with open(infile, "w") as f:
            f.write(script)
        flags = "-skiprun " if "syntax-only" in m else ""
        cmd = f'"$LMP" -nocite -log none {flags}-in "{infile}"'
    elif block.lang == "python":
        pyfile = os.path.join(work, f"doc_example_{block.line}.py")
        with open(pyfile, "w") as f:
            f.write(block.code)
        cmd = f'"${{DOC_TEST_PYTHON:-/usr/bin/python3}}" "{pyfile}"'
    else:
        cmd = block.code
    wrapper = ""
    if "lmp-args" in m:
        wrapper = (f'real_lmp="$LMP"; printf \'#!/bin/sh\\nexec "%s" "$@" {m["lmp-args"]}\\n\' '
                   f'"$real_lmp" > "{work}/.lmp-doc"; chmod +x "{work}/.lmp-doc"; '
                   f'export LMP="{work}/.lmp-doc"\n')
    full = f'set -e -o pipefail\nsource "{env_file}"\n{wrapper}cd "{work}"\n{cmd}\n'
    t0 = time.time()
    try:
        proc = subprocess.run(["bash", "-c", full], capture_output=True, text=True,
                              timeout=TIMEOUT)
        rc, out = proc.returncode, proc.stdout + proc.stderr
    except subprocess.TimeoutExpired as e:
        rc, out = -1, f"timed out after {TIMEOUT} s\n{e.stdout or ''}"
    # a block fails on its status, and on what LAMMPS reports without failing: an ERROR line
    # (whatever the status), a plugin that did not load ("plugin load cementplugin.so" without
    # a path prints "Open of file ... failed" and goes on, the styles then missing), and the
    # set check's warning of a scene that blows itself apart
    if rc == 0 and re.search(FAILING_OUTPUT, out, re.M):
        rc = 1
    return rc, out, time.time() - t0


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    if len(args) < 2:
        print(__doc__)
        return 2
    repo, build = os.path.abspath(args[0]), os.path.abspath(args[1])
    if not os.path.isfile(os.path.join(build, "lammps.env")):
        print(f"{build}/lammps.env not found: run tools/setup.sh (it writes it) first")
        return 77    # ctest: skipped
    only = args[2:] if "--only" in argv else []
    errors, per_file = [], []
    for path in doc_files(repo):
        rel = os.path.relpath(path, repo)
        if only and rel not in only:
            continue
        with open(path) as f:
            text = f.read()
        m = re.search(r"<!--\s*doc-test:\s*skip-file(.*?)-->", text)
        if m:
            if not m.group(1).strip():
                errors.append(f"{rel}: 'doc-test: skip-file' needs a reason")
            if "--list" in argv:
                print(f"skip  {rel} (whole file: {m.group(1).strip()})")
            continue
        parse = rst_blocks if path.endswith(".rst") else markdown_blocks
        per_file.append((rel, parse(rel, text, errors)))

    failures, nrun, nskip = [], 0, 0
    t_all = time.time()
    for rel, blocks in per_file:
        work = None
        for b in blocks:
            lang = RUN_LANGS.get(b.lang)
            if lang is None and b.lang not in TEXT_LANGS:
                errors.append(f"{b.where()}: unknown language '{b.lang}' (run: "
                              f"{', '.join(sorted(RUN_LANGS))}; never run: "
                              f"{', '.join(sorted(TEXT_LANGS))})")
                continue
            b.lang = lang or "text"
            if b.lang == "text":
                continue
            if "skip" in b.markers:
                if not b.markers["skip"]:
                    errors.append(f"{b.where()}: 'doc-test: skip' needs a reason")
                nskip += 1
                if "--list" in argv:
                    print(f"skip  {b.where()} ({b.markers['skip']})")
                continue
            if "--list" in argv:
                print(f"run   {b.where()} [{b.lang}] {' '.join(f'{k}={v}' for k, v in b.markers.items())}")
                continue
            if work is None:
                work = tempfile.mkdtemp(prefix="doc_test_")
                copy_repo(repo, work)
                os.symlink(build, os.path.join(work, "build"))
            rc, out, dt = run_block(b, repo, build, work)
            nrun += 1
            status = "ok" if rc == 0 else f"FAILED (status {rc})"
            print(f"{status:>6}  {b.where()} [{b.lang}] {dt:.1f} s", flush=True)
            if rc != 0:
                tail = "\n".join(out.strip().split("\n")[-25:])
                failures.append(f"{b.where()} [{b.lang}]:\n{b.code}--- output (last lines):\n{tail}")
        if work:
            shutil.rmtree(work, ignore_errors=True)
    for e in errors:
        print(f"CONVENTION: {e}")
    for f in failures:
        print(f"\n==== {f}")
    print(f"\ndoc examples: {nrun} run, {nskip} skipped, {len(failures)} failed, "
          f"{len(errors)} convention errors, {time.time() - t_all:.0f} s")
    return 1 if failures or errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

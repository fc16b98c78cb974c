#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""The docs-as-tests extractor catches what it must (ctest docs.extractor): a page with a failing
LAMMPS example, a plugin that does not load, a shell example that fails, a block without a
language, an indented code block and a skip without a reason must fail the run and be named
(by the line of the fence or directive);
the good examples (run, skip, after, syntax-only, lmp-args) must pass.
Usage: test_doc_examples.py REPO BUILD"""
import os
import subprocess
import sys
import tempfile

GOOD_MD = """# good
<!-- doc-test: skip it sets up the machine -->
```sh
exit 1
```

```sh
source build/lammps.env
test -f inputs/fig12.in && echo made > made.txt
```

```sh
cat made.txt
```

```text
output, never run
```

<!-- doc-test: lmp-args -var n 3 -->
```sh
echo 'print "N=${n}"' > n.in
$LMP -nocite -log none -in n.in | grep -q "N=3"
```
"""

GOOD_RST = """Examples
""""""""

.. doc-test: skip syntax

.. code-block:: LAMMPS

   bond_style cement keyword value ...

.. doc-test: after tests/docs/example_box.in

.. code-block:: LAMMPS

   bond_style cement
   bond_coeff * zones 500 500 500 set 0.1 0.02 widths relative

.. doc-test: after tests/docs/example_box.in; syntax-only

.. code-block:: LAMMPS

   run 1000000000
"""

BAD_MD = """# bad

```sh
false
```

```
no language
```

Text.

    indented code

<!-- doc-test: skip -->
```sh
true
```
"""

BAD_RST = """.. code-block:: LAMMPS

   plugin load cementplugin.so
   bond_style nonsense

.. code-block:: LAMMPS

   plugin load cementplugin.so

.. code-block:: fortran

   x = 1
"""


def make(root, md, rst, repo):
    os.makedirs(os.path.join(root, "doc"))
    os.makedirs(os.path.join(root, "inputs"))
    os.makedirs(os.path.join(root, "tests", "docs"))
    with open(os.path.join(root, "README.md"), "w") as f:
        f.write(md)
    with open(os.path.join(root, "doc", "page.rst"), "w") as f:
        f.write(rst)
    with open(os.path.join(root, "inputs", "fig12.in"), "w") as f:
        f.write("# placeholder\n")
    with open(os.path.join(repo, "tests", "docs", "example_box.in")) as src, \
            open(os.path.join(root, "tests", "docs", "example_box.in"), "w") as dst:
        dst.write(src.read())


def run(root, build):
    tool = os.path.join(os.path.dirname(os.path.abspath(__file__)), "run_doc_examples.py")
    p = subprocess.run([sys.executable, tool, root, build], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def main():
    repo, build = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    if not os.path.isfile(os.path.join(build, "lammps.env")):
        print("no lammps.env in the build folder: run tools/setup.sh")
        return 77
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        good = os.path.join(tmp, "good")
        make(good, GOOD_MD, GOOD_RST, repo)
        rc, out = run(good, build)
        if rc != 0:
            problems.append(f"the good page failed (status {rc}):\n{out}")
        if "5 run, 2 skipped, 0 failed, 0 convention errors" not in out:
            problems.append(f"the good page's counts are wrong:\n{out}")

        bad = os.path.join(tmp, "bad")
        make(bad, BAD_MD, BAD_RST, repo)
        rc, out = run(bad, build)
        if rc != 1:
            problems.append(f"the bad page passed (status {rc}):\n{out}")
        for expect in ["FAILED (status 1)  README.md:3 [sh]",
                       "README.md:7: a fenced code block needs a language",
                       "README.md:13: an indented code block",
                       "README.md:16: 'doc-test: skip' needs a reason",
                       "FAILED (status 1)  doc/page.rst:1 [lammps]",
                       "FAILED (status 1)  doc/page.rst:6 [lammps]",
                       "doc/page.rst:10: unknown language 'fortran'"]:
            if expect not in out:
                problems.append(f"not reported: {expect!r}")
        if problems:
            print(out)
    for p in problems:
        print("PROBLEM:", p)
    print("extractor self-test:", "FAILED" if problems else "ok")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

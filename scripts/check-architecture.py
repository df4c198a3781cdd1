#!/usr/bin/env python3
"""Enforces the layering of docs/architecture.md on #include lines.

    scripts/check-architecture.py [--root DIR] [--expect-marked]

Scans the source folders of the layers below (those that exist) and fails,
listing every offending line, when a file includes something its layer may not
see. Registered with ctest as unit.architecture.include_rules
(tests/architecture/CMakeLists.txt).

Rules, per folder:
  hal/                 C++ standard headers and tsswarm/hal/ only.
  controller/          C++ standard headers, tsswarm/hal/, tsswarm/protocol/
                       (the shared wire headers), tsswarm/controller/.
  experiment/          C++ standard headers, tsswarm/hal/, tsswarm/protocol/,
                       tsswarm/experiment/ (the TAM experiment layer knows no
                       world: neither the simulator nor an app).
  sim-hal/             anything but tsswarm/controller/, tsswarm/runtime/,
                       tsswarm/app/ (it implements hal; apps compose).
  runtime/linux-board/ anything but tsswarm/sim/ and tsswarm/app/ (its robot
                       executable is a composition root like apps/).
  protocol/            C99 only: standard C headers and other protocol headers.
  firmware/            C99 only: headers ending in .h, never a tsswarm/ C++
                       header other than tsswarm/protocol/.
A quoted include that climbs out of its folder ("../") is refused everywhere.

Determinism (docs/architecture.md): hal/, controller/, experiment/, sim-hal/
and protocol/ must not read a wall clock or an entropy source; time comes from
the injected StepClock (experiment/: the time passed with each event) and
randomness from the seeded per-robot streams.

--expect-marked checks the checker: it passes iff the lines reported are
exactly the lines carrying a `// violation` or `/* violation` comment
(tests/architecture/fixtures/violations is such a tree).
"""
from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

SOURCE_SUFFIXES = {".h", ".hpp", ".hh", ".hxx", ".c", ".cc", ".cpp", ".cxx", ".ipp", ".inl"}

# The C standard library's headers (C99 plus C11's additions). The only
# extension-bearing headers a C++ layer with "standard headers only" may use.
C_STD_HEADERS = {
    "assert.h", "complex.h", "ctype.h", "errno.h", "fenv.h", "float.h", "inttypes.h",
    "iso646.h", "limits.h", "locale.h", "math.h", "setjmp.h", "signal.h", "stdalign.h",
    "stdarg.h", "stdatomic.h", "stdbool.h", "stddef.h", "stdint.h", "stdio.h",
    "stdlib.h", "stdnoreturn.h", "string.h", "tgmath.h", "time.h", "uchar.h",
    "wchar.h", "wctype.h",
}
# Freestanding-friendly subset the wire-format headers may use.
C_PROTOCOL_HEADERS = {"stdint.h", "stdbool.h", "stddef.h", "string.h", "assert.h", "limits.h"}

MARK_RE = re.compile(r"(//|/\*)\s*violation\b")
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
LINE_COMMENT_RE = re.compile(r"//.*$")
BLOCK_COMMENT_RE = re.compile(r"/\*.*?\*/", re.S)
STRING_RE = re.compile(r'"(?:\\.|[^"\\])*"')

# Reading the wall clock or the OS's entropy makes a run depend on when and
# where it ran. Declarations such as `double time() const` are not matched:
# only the clock types and the C calls in their calling forms are.
NONDETERMINISM = [
    re.compile(r"\b(system_clock|steady_clock|high_resolution_clock|utc_clock|file_clock|random_device)\b"),
    re.compile(r"\b(gettimeofday|clock_gettime|timespec_get|getrandom)\s*\("),
    re.compile(r"(?<![\w.>])(?:std::|::)?(time)\s*\(\s*(?:nullptr|NULL|0\s*\)|&)"),
    re.compile(r"(?<![\w.>])(?:std::|::)?(s?rand)\s*\("),
]


def is_cxx_std(header: str) -> bool:
    """<vector>, <cstdint>, <span>...: no directory, no extension."""
    return "/" not in header and "." not in header


def rule_hal(inc: str, angled: bool) -> str | None:
    if inc.startswith("tsswarm/hal/"):
        return None
    if angled and (is_cxx_std(inc) or inc in C_STD_HEADERS):
        return None
    return "hal/ may include only C++ standard headers and tsswarm/hal/"


def rule_controller(inc: str, angled: bool) -> str | None:
    if inc.startswith(("tsswarm/hal/", "tsswarm/protocol/", "tsswarm/controller/")):
        return None
    if angled and (is_cxx_std(inc) or inc in C_STD_HEADERS):
        return None
    return ("controller/ may include only C++ standard headers, tsswarm/hal/, tsswarm/protocol/ "
            "and tsswarm/controller/")


def rule_experiment(inc: str, angled: bool) -> str | None:
    if inc.startswith(("tsswarm/hal/", "tsswarm/protocol/", "tsswarm/experiment/")):
        return None
    if angled and (is_cxx_std(inc) or inc in C_STD_HEADERS):
        return None
    return ("experiment/ may include only C++ standard headers, tsswarm/hal/, tsswarm/protocol/ "
            "and tsswarm/experiment/")


def forbid(*prefixes: str, layer: str):
    def rule(inc: str, angled: bool) -> str | None:
        for p in prefixes:
            if inc.startswith(p):
                return f"{layer} must not include {p}"
        return None
    return rule


def rule_protocol(inc: str, angled: bool) -> str | None:
    if not inc.endswith(".h"):
        return "protocol/ is plain C99: headers ending in .h only"
    if angled and inc in C_PROTOCOL_HEADERS:
        return None
    if inc.startswith("tsswarm/protocol/") or ("/" not in inc and not angled):
        return None
    return "protocol/ may include only <stdint.h>, <stdbool.h>, <stddef.h>, <string.h>, <assert.h>, <limits.h> and other protocol headers"


def rule_firmware(inc: str, angled: bool) -> str | None:
    if not inc.endswith(".h"):
        return "firmware/ is C99 and never includes C++ headers"
    if inc.startswith("tsswarm/") and not inc.startswith("tsswarm/protocol/"):
        return "firmware/ may include tsswarm/protocol/ only, never the C++ layers"
    return None


# (folder, include rule, checked for nondeterminism)
LAYERS = [
    ("hal", rule_hal, True),
    ("controller", rule_controller, True),
    ("experiment", rule_experiment, True),
    ("sim-hal", forbid("tsswarm/controller/", "tsswarm/runtime/", "tsswarm/app/", layer="sim-hal/"), True),
    ("runtime/linux-board", forbid("tsswarm/sim/", "tsswarm/app/", layer="runtime/linux-board/"), False),
    ("runtime/coordinator", forbid("tsswarm/sim/", "tsswarm/app/", "tsswarm/controller/", layer="runtime/coordinator/"), False),
    ("protocol", rule_protocol, True),
    ("firmware", rule_firmware, False),
]


def strip_comments_and_strings(text: str) -> str:
    text = BLOCK_COMMENT_RE.sub(lambda m: "\n" * m.group(0).count("\n"), text)
    out = []
    for line in text.splitlines():
        if INCLUDE_RE.match(line):
            out.append("")  # handled separately
            continue
        line = LINE_COMMENT_RE.sub("", line)
        out.append(STRING_RE.sub('""', line))
    return "\n".join(out)


def check_file(path: Path, root: Path, layer_dir: Path, rule, check_time: bool) -> list[tuple[str, int, str]]:
    """Returns (file, line, message) for every violation in one file."""
    errors = []
    rel = str(path.relative_to(root))
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as e:
        return [(rel, 0, f"cannot read: {e}")]
    for no, line in enumerate(text.splitlines(), 1):
        m = INCLUDE_RE.match(line)
        if not m:
            continue
        angled, inc = m.group(1) == "<", m.group(2).strip()
        if not angled and ".." in Path(inc).parts:
            errors.append((rel, no, f"#include \"{inc}\": climbs out of its folder; include by tsswarm/... path"))
            continue
        # A quoted include of a file next to this one (private header) is the
        # layer's own business.
        if not angled and (path.parent / inc).is_file() and (path.parent / inc).resolve().is_relative_to(layer_dir.resolve()):
            continue
        why = rule(inc, angled)
        if why:
            errors.append((rel, no, f"#include {m.group(1)}{inc}{'>' if angled else chr(34)}: {why}"))
    if check_time:
        code = strip_comments_and_strings(text)
        for no, line in enumerate(code.splitlines(), 1):
            for pattern in NONDETERMINISM:
                for m in pattern.finditer(line):
                    errors.append((rel, no, f"uses {m.group(1)}: wall clock / entropy is forbidden here "
                                   "(use the injected StepClock and the seeded RandomStream)"))
    return errors


def marked_lines(root: Path, files: list[Path]) -> set[tuple[str, int]]:
    marks = set()
    for path in files:
        for no, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            if MARK_RE.search(line):
                marks.add((str(path.relative_to(root)), no))
    return marks


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", type=Path, default=Path(__file__).resolve().parent.parent,
                    help="source tree to check (default: this repository)")
    ap.add_argument("--expect-marked", action="store_true",
                    help="pass iff exactly the lines marked '// violation' are reported")
    args = ap.parse_args(argv)
    root = args.root.resolve()
    errors: list[tuple[str, int, str]] = []
    files: list[Path] = []
    for folder, rule, check_time in LAYERS:
        layer_dir = root / folder
        if not layer_dir.is_dir():
            continue
        for path in sorted(layer_dir.rglob("*")):
            if path.suffix in SOURCE_SUFFIXES and path.is_file():
                files.append(path)
                errors += check_file(path, root, layer_dir, rule, check_time)
    if not files:
        print(f"check-architecture: no source files under {root}", file=sys.stderr)
        return 2
    for rel, no, msg in errors:
        print(f"{rel}:{no}: {msg}")
    print(f"check-architecture: {len(files)} files, {len(errors)} violation(s)")
    if not args.expect_marked:
        return 1 if errors else 0
    reported = {(rel, no) for rel, no, _ in errors}
    marks = marked_lines(root, files)
    for rel, no in sorted(marks - reported):
        print(f"{rel}:{no}: marked as a violation but not reported")
    for rel, no in sorted(reported - marks):
        print(f"{rel}:{no}: reported but not marked as a violation")
    ok = reported == marks
    print(f"check-architecture: self-test {'passed' if ok else 'FAILED'} ({len(marks)} marked lines)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

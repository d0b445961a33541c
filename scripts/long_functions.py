#!/usr/bin/env python3
"""Lists the C++ functions of the tree by length, longest first.

For keeping functions short (issue 26 asks for none over about 120 lines): it reads the
sources as text, strips comments, strings and character literals, and follows the braces.
A brace opened at namespace, class or file level after a parenthesised header is a
function; its length runs from the line its header starts on to its closing brace.
Lambdas and local classes count towards the function they stand in. It is a reader's
aid, not a parser: a macro that hides a brace can fool it.

Usage: scripts/long_functions.py [--min N] [--top N] [DIR ...]
(default: the C++ of core, studies, optimize, app, python and cluster, every length).
"""
import argparse
import pathlib
import re
import sys

SOURCES = ("core", "studies", "optimize", "app", "python", "cluster")
ENDINGS = {".cpp", ".hpp", ".h", ".cc"}
# What opens a namespace, a class (perhaps alignas(...) or a template) or an extern "C" block.
CONTAINER = re.compile(r'^(template\s*<[^{]*>\s*)?(namespace|struct|class|union|enum)\b|^extern\s*"C"\s*$')


def blank_out(text):
    """The text with comments, strings and character literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            open_paren = text.find("(", i)
            delimiter = text[i + 2:open_paren]
            j = text.find(")" + delimiter + '"', open_paren)
            j = n if j < 0 else j + len(delimiter) + 2
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else c)
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(length, first line, name) of each function defined in the file."""
    text = blank_out(path.read_text(errors="replace"))
    found = []
    stack = []  # per open brace: "container", "function" (with its start) or "other"
    header_start = 0  # offset where the text before the next brace began
    line_of = lambda offset: text.count("\n", 0, offset) + 1
    for i, c in enumerate(text):
        if c == ";":
            header_start = i + 1
        elif c == "{":
            header = text[header_start:i]
            at_top = all(kind == "container" for kind, _, _ in stack)
            # A preprocessor line before the header is not part of it.
            header_lines = [l for l in header.split("\n") if not l.lstrip().startswith("#")]
            header = "\n".join(header_lines)
            if at_top and CONTAINER.search(header.strip()):
                stack.append(("container", 0, ""))
            elif at_top and "(" in header and not re.search(r"=\s*$", header.strip()):
                name = re.search(r"([~\w:<>=!+\-*/\[\]]+)\s*\(", header)
                start = header_start + len(header) - len(header.lstrip())
                stack.append(("function", start, name.group(1) if name else "?"))
            else:
                stack.append(("other", 0, ""))
            header_start = i + 1
        elif c == "}":
            if stack:
                kind, start, name = stack.pop()
                if kind == "function":
                    first, last = line_of(start), line_of(i)
                    found.append((last - first + 1, first, name))
            header_start = i + 1
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dirs", nargs="*", help="folders to read (default: " + ", ".join(SOURCES) + ")")
    parser.add_argument("--min", type=int, default=0, help="list only functions of at least this many lines")
    parser.add_argument("--top", type=int, default=0, help="list only the longest N")
    args = parser.parse_args()
    root = pathlib.Path(__file__).resolve().parent.parent
    dirs = [pathlib.Path(d) for d in args.dirs] or [root / d for d in SOURCES]
    rows = []
    for d in dirs:
        for path in sorted(d.rglob("*")):
            if path.suffix in ENDINGS and path.is_file():
                shown = path.relative_to(root) if path.is_relative_to(root) else path
                rows += [(length, f"{shown}:{line}", name) for length, line, name in functions(path)]
    rows.sort(key=lambda r: (-r[0], r[1]))
    rows = [r for r in rows if r[0] >= args.min]
    if args.top:
        rows = rows[: args.top]
    for length, where, name in rows:
        print(f"{length:5d}  {where}  {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

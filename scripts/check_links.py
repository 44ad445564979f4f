#!/usr/bin/env python3
"""Every relative link and image path in the repository's Markdown files resolves.

    /usr/bin/python3 scripts/check_links.py [--root DIR] [--anchors] [FILE.md ...]

Reads README.md and every *.md under docs/ (or the files given), finds inline links and images
([text](target), ![alt](target)) and reference definitions ([name]: target) outside code (fenced blocks and
`inline code`), and checks that each relative target exists, relative to the file that holds it. Web links
(http:, https:, mailto:) are not followed. With --anchors, a #fragment (in-page, or on a link to another
Markdown file) must also name one of that file's headings (GitHub's slugs). Prints one line per broken link,
`file:line: target`, and exits 1 if there is any, 0 otherwise. Standard library only.
"""
import argparse
import os
import re
import sys
import unicodedata
import urllib.parse

INLINE = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*<?([^()\s<>]+(?:\([^()\s]*\)[^()\s<>]*)*)>?(?:\s+[\"'(][^)]*)?\)")
REFDEF = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$")
FENCE = re.compile(r"^\s{0,3}(```|~~~)")
CODE_SPAN = re.compile(r"(`+)(?:.+?)\1")
EXTERNAL = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")


def markdown_files(root):
    out = []
    if os.path.exists(os.path.join(root, "README.md")):
        out.append(os.path.join(root, "README.md"))
    for base, dirs, files in os.walk(os.path.join(root, "docs")):
        dirs.sort()
        out += [os.path.join(base, f) for f in sorted(files) if f.endswith(".md")]
    return out


def links(path):
    """(line number, target) of every link outside code in one Markdown file."""
    in_fence = None
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            m = FENCE.match(line)
            if m:
                if in_fence is None:
                    in_fence = m.group(1)
                elif m.group(1) == in_fence:
                    in_fence = None
                continue
            if in_fence is not None:
                continue
            text = CODE_SPAN.sub("", line)
            for m in INLINE.finditer(text):
                yield n, m.group(1)
            m = REFDEF.match(text)
            if m:
                yield n, m.group(1)


def slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped (letters, digits, _, - and spaces kept),
    spaces to hyphens."""
    s = heading.strip().lower()
    s = re.sub(r"`|\*\*|__", "", s)
    s = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", s)   # a link in a heading keeps its text
    kept = []
    for ch in s:
        cat = unicodedata.category(ch)
        if ch in "-_ " or cat[0] in "LN" or cat == "Mn":
            kept.append(ch)
    return "".join(kept).replace(" ", "-")


def anchors(path, cache={}):
    if path not in cache:
        seen, out, in_fence = {}, set(), None
        with open(path, encoding="utf-8") as f:
            for line in f:
                m = FENCE.match(line)
                if m:
                    in_fence = m.group(1) if in_fence is None else (None if m.group(1) == in_fence else in_fence)
                    continue
                if in_fence is None and re.match(r"^#{1,6}\s", line):
                    base = slug(line.lstrip("#"))
                    k = seen.get(base, 0)
                    seen[base] = k + 1
                    out.add(base if k == 0 else f"{base}-{k}")
        cache[path] = out
    return cache[path]


def check(files, root, with_anchors):
    broken = []
    for md in files:
        for n, target in links(md):
            if EXTERNAL.match(target):
                continue
            if target.startswith("#"):
                if with_anchors and target[1:].lower() not in anchors(md):
                    broken.append((md, n, target + "  (no such heading)"))
                continue
            raw, _, frag = target.partition("#")
            rel = urllib.parse.unquote(raw)
            dest = os.path.normpath(os.path.join(root if rel.startswith("/") else os.path.dirname(md),
                                                 rel.lstrip("/")))
            if not os.path.exists(dest):
                broken.append((md, n, target))
            elif with_anchors and frag and dest.endswith(".md") and frag.lower() not in anchors(dest):
                broken.append((md, n, target + "  (no such heading)"))
    return broken


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("files", nargs="*", help="Markdown files (default: README.md and docs/**/*.md)")
    p.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    p.add_argument("--anchors", action="store_true", help="also check #fragments on links to Markdown files")
    a = p.parse_args(argv)
    root = os.path.abspath(a.root)
    files = [os.path.abspath(f) for f in a.files] or markdown_files(root)
    broken = check(files, root, a.anchors)
    for md, n, target in broken:
        print(f"{os.path.relpath(md, root)}:{n}: {target}")
    print(f"{len(files)} files, {len(broken)} broken links", file=sys.stderr)
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())

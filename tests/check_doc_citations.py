#!/usr/bin/env python3
"""The repository cites only itself: the code cites docs/PAGE.md §N, never the specification.

Fails, listing every offence, when
- a file names one of the specification files that live outside the repository (the brief's
  method, accelerometer and command-line pages) or a path into the shared folder beside it;
- a citation `docs/PAGE.md §N` names a page that does not exist, or a section N that the page
  does not number (`## N. Title`);
- a relative link or #anchor in README.md or docs/*.md, or a docs page's #anchor named anywhere,
  leads nowhere.

Usage: check_doc_citations.py SOURCE_DIR
"""
import os
import re
import subprocess
import sys

# Spelled in pieces so that this file does not name them itself.
FORBIDDEN = [re.compile(r"\b" + name + r"\.md\b") for name in ("METHOD", "ACCEL", "CLI")]
FORBIDDEN.append(re.compile(re.escape("..") + "/" + "shared"))
CITATION = re.compile(r"docs/([A-Za-z0-9_-]+)\.md((?:\s*(?:,|and)?\s*§\s*\d+)+)")
SECTION_NUMBER = re.compile(r"§\s*(\d+)")
DOC_ANCHOR = re.compile(r"docs/([A-Za-z0-9_-]+\.md)#([\w-]+)")
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
NUMBERED_HEADING = re.compile(r"^## (\d+)\. ")


def repository_files(root):
    """Tracked and untracked-but-not-ignored files; a walk that skips build folders otherwise."""
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-co", "--exclude-standard", "-z"],
                             check=True, capture_output=True).stdout.decode()
        return sorted(f for f in out.split("\0") if f and os.path.isfile(os.path.join(root, f)))
    except (OSError, subprocess.CalledProcessError):
        found = []
        for d, dirs, files in os.walk(root):
            dirs[:] = [x for x in dirs if not x.startswith(("build", ".git"))]
            found += [os.path.relpath(os.path.join(d, f), root) for f in files]
        return sorted(found)


def read_text(path):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except (UnicodeDecodeError, OSError):
        return None


def markdown_lines(text):
    """The lines outside fenced code blocks, with their numbers."""
    fenced = False
    for number, line in enumerate(text.split("\n"), 1):
        if line.startswith("```"):
            fenced = not fenced
            continue
        if not fenced:
            yield number, line


def anchor(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[`*_]", "", heading.strip()).lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def page_structure(path):
    """A markdown page's anchors and the section numbers of its `## N. Title` headings."""
    anchors, numbers, seen = set(), set(), {}
    for _, line in markdown_lines(read_text(path) or ""):
        m = re.match(r"^(#{1,6}) (.*)$", line)
        if not m:
            continue
        a = anchor(m.group(2))
        count = seen.get(a, 0)
        seen[a] = count + 1
        anchors.add(a if count == 0 else f"{a}-{count}")
        n = NUMBERED_HEADING.match(line)
        if n:
            numbers.add(int(n.group(1)))
    return anchors, numbers


def check(root):
    problems = []
    structures = {}

    def structure(path):
        if path not in structures:
            structures[path] = page_structure(path)
        return structures[path]

    for rel in repository_files(root):
        text = read_text(os.path.join(root, rel))
        if text is None:
            continue
        for number, line in enumerate(text.split("\n"), 1):
            for pattern in FORBIDDEN:
                if pattern.search(line):
                    problems.append(f"{rel}:{number}: names a file outside the repository: {line.strip()}")
            for m in CITATION.finditer(line):
                page = os.path.join(root, "docs", m.group(1) + ".md")
                if not os.path.isfile(page):
                    problems.append(f"{rel}:{number}: cites docs/{m.group(1)}.md, which does not exist")
                    continue
                _, numbers = structure(page)
                for n in SECTION_NUMBER.findall(m.group(2)):
                    if int(n) not in numbers:
                        problems.append(f"{rel}:{number}: cites docs/{m.group(1)}.md §{n}, "
                                        f"which has no section '## {n}. …'")
            for m in DOC_ANCHOR.finditer(line):
                page = os.path.join(root, "docs", m.group(1))
                if not os.path.isfile(page) or m.group(2) not in structure(page)[0]:
                    problems.append(f"{rel}:{number}: docs/{m.group(1)}#{m.group(2)} leads nowhere")

    pages = ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(root, "docs"))
                                   if f.endswith(".md"))
    for rel in pages:
        path = os.path.join(root, rel)
        for number, line in markdown_lines(read_text(path) or ""):
            for target in LINK.findall(line):
                if re.match(r"^[a-z]+:", target):
                    continue
                file_part, _, fragment = target.partition("#")
                dest = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
                if not os.path.exists(dest):
                    problems.append(f"{rel}:{number}: link to {target}: no such file")
                    continue
                if fragment and dest.endswith(".md") and fragment not in structure(dest)[0]:
                    problems.append(f"{rel}:{number}: link to {target}: no such anchor")
    return problems


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    problems = check(root)
    for p in problems:
        print(p)
    print(f"{len(problems)} problem(s)" if problems else "every citation and link resolves")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The size rules of the project brief: no product source file (core/, app/, widgets/; C++
sources and headers) over 500 lines, no function over 60 lines (from the line of its name to its
closing brace, as Universal Ctags finds the definition and its end; a lambda counts as part of
the function that holds it).

The known offenders below are being cut down; each entry goes when its file or function is
fixed. The check fails on any offender that is not listed, and on a listed one that no longer
exceeds its limit (or no longer exists), so the list can only shrink.
usage: check_size.py SOURCE_DIR [CTAGS]"""
import json, pathlib, re, subprocess, sys

FILE_LIMIT = 500
FUNCTION_LIMIT = 60
PARTS = ('core', 'app', 'widgets')
SUFFIXES = ('.cpp', '.h')

# Files over FILE_LIMIT lines, by path from the source folder.
KNOWN_LONG_FILES = {
}
# Functions over FUNCTION_LIMIT lines: (file, qualified name; an anonymous namespace is "(anon)").
KNOWN_LONG_FUNCTIONS = {
}

ANONYMOUS = re.compile(r'__anon[0-9a-f]+')


def sources(root):
    for part in PARTS:
        for path in sorted((root / part).rglob('*')):
            if path.suffix in SUFFIXES and path.is_file():
                yield path.relative_to(root).as_posix()


def long_files(root, files):
    found = {}
    for name in files:
        with open(root / name, encoding='utf-8') as f:
            count = sum(1 for _ in f)
        if count > FILE_LIMIT:
            found[name] = count
    return found


def long_functions(root, files, ctags):
    """{(file, qualified name): [(line, length)]} of the definitions over FUNCTION_LIMIT."""
    try:
        run = subprocess.run([ctags, '--output-format=json', '--sort=no', '--language-force=C++',
                              '--kinds-C++=f', '--fields=+nes', '-L', '-', '-o', '-'],
                             cwd=root, input='\n'.join(files), capture_output=True, text=True)
    except OSError as e:
        sys.exit(f'no Universal Ctags ({ctags}): {e}')
    if run.returncode != 0:
        sys.exit(f'{ctags} failed: {run.stderr.strip()}')
    found = {}
    for line in run.stdout.splitlines():
        tag = json.loads(line)
        if tag.get('_type') != 'tag' or tag['name'].startswith('__anon'):
            continue  # a lambda: part of its function
        if 'end' not in tag:
            sys.exit(f'{tag["path"]}:{tag["line"]}: ctags found no end of {tag["name"]}')
        length = tag['end'] - tag['line'] + 1
        if length > FUNCTION_LIMIT:
            scope = ANONYMOUS.sub('(anon)', tag.get('scope', ''))
            name = f'{scope}::{tag["name"]}' if scope else tag['name']
            found.setdefault((tag['path'], name), []).append((tag['line'], length))
    return found


def main():
    root = pathlib.Path(sys.argv[1])
    ctags = sys.argv[2] if len(sys.argv) > 2 else 'ctags'
    files = list(sources(root))
    problems = []
    files_over = long_files(root, files)
    for name, count in sorted(files_over.items()):
        if name not in KNOWN_LONG_FILES:
            problems.append(f'{name}:1: {count} lines, over {FILE_LIMIT}')
    for name in sorted(KNOWN_LONG_FILES - files_over.keys()):
        problems.append(f'{name}: listed as over {FILE_LIMIT} lines but is not: take it off KNOWN_LONG_FILES')
    functions_over = long_functions(root, files, ctags)
    for (name, function), places in sorted(functions_over.items()):
        if (name, function) not in KNOWN_LONG_FUNCTIONS:
            for line, length in places:
                problems.append(f'{name}:{line}: {function} is {length} lines, over {FUNCTION_LIMIT}')
    for name, function in sorted(KNOWN_LONG_FUNCTIONS - functions_over.keys()):
        problems.append(f'{name}: {function} is listed as over {FUNCTION_LIMIT} lines but is not: '
                        'take it off KNOWN_LONG_FUNCTIONS')
    for p in problems:
        print(p)
    print(f'{len(problems)} problem(s) in {len(files)} files')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())

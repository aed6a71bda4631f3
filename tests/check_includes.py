#!/usr/bin/env python3
"""The folders show the targets (docs/code.md §4): every quoted include of a project header names
exactly one file by its path from one include root (core/include, widgets/, app/; core/src and
the tests may include a file beside them), and the dependencies point app -> widgets -> core: the
core includes nothing of widgets/ or app/, widgets/ nothing of app/, and the report nothing of the
CLI's internals (app/cli/).
usage: check_includes.py SOURCE_DIR"""
import pathlib, re, sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)

def main():
    root = pathlib.Path(sys.argv[1])
    roots = {'core': root / 'core' / 'include', 'widgets': root / 'widgets', 'app': root / 'app'}
    # What each part may include from: itself and what it depends on.
    allowed = {'core': {'core'}, 'widgets': {'core', 'widgets'}, 'app': {'core', 'widgets', 'app'},
               'tests': {'core', 'widgets', 'app'}, 'bench': {'core'}}
    problems = []
    for part, may in allowed.items():
        for path in sorted((root / part).rglob('*')):
            if path.suffix not in ('.h', '.cpp') or 'build' in path.relative_to(root).parts[:1]:
                continue
            for name in INCLUDE.findall(path.read_text(encoding='utf-8')):
                where = f'{path.relative_to(root)}: "{name}"'
                if name.startswith('ui_'):
                    continue  # uic's output
                if (path.parent / name).is_file():
                    if part in ('widgets', 'app'):
                        problems.append(f'{where}: name it by its path from the include root')
                    continue  # a file beside the includer (core/src, tests)
                found = [r for r, d in roots.items() if (d / name).is_file()]
                if len(found) > 1:
                    problems.append(f'{where} names a file under {len(found)} include roots: {found}')
                elif found and found[0] not in may:
                    problems.append(f'{where} is in {found[0]}/, which {part}/ must not include')
                elif found and path.is_relative_to(root / 'app' / 'report') and name.startswith('cli/'):
                    problems.append(f'{where}: the report includes nothing of the CLI (app/common is shared)')
                elif not found and part in ('widgets', 'app') and name.endswith('.h') and '/' not in name:
                    problems.append(f'{where} is not a path from an include root')
    for p in problems:
        print(p)
    print(f'{len(problems)} problem(s)')
    return 1 if problems else 0

if __name__ == '__main__':
    sys.exit(main())

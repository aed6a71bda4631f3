#!/usr/bin/env python3
"""The translations are complete (docs/translations.md): lupdate, run over copies of the .ts files,
finds no message left unfinished, and every plural message has the forms its language needs
(Ukrainian and Russian three, English two).
usage: check_translations.py LUPDATE SOURCE_DIR"""
import pathlib, shutil, subprocess, sys, tempfile
import xml.etree.ElementTree as ET

FORMS = {'uk': 3, 'ru': 3, 'en': 2}

def main():
    lupdate, root = sys.argv[1], pathlib.Path(sys.argv[2])
    sources = [str(root / 'widgets'), str(root / 'app' / 'gui')]
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        for lang, forms in FORMS.items():
            copy = pathlib.Path(tmp) / f'compensim_{lang}.ts'
            shutil.copy(root / 'translations' / copy.name, copy)
            extra = ['-pluralonly'] if lang == 'en' else []
            subprocess.run([lupdate, '-no-obsolete', '-locations', 'none', *extra, *sources, '-ts', str(copy)],
                           check=True, stdout=subprocess.DEVNULL)
            messages = list(ET.parse(copy).getroot().iter('message'))
            if lang != 'en' and not messages:
                problems.append(f'{lang}: no messages at all')
            for m in messages:
                source = m.findtext('source')
                tr = m.find('translation')
                if tr.get('type') in ('unfinished', 'obsolete', 'vanished'):
                    problems.append(f'{lang}: unfinished: {source!r}')
                elif m.get('numerus') == 'yes':
                    got = [f.text for f in tr.findall('numerusform')]
                    if len(got) != forms or not all(got) or not all('%n' in f for f in got):
                        problems.append(f'{lang}: plural forms {got!r} for {source!r}')
    for p in problems:
        print(p)
    print(f'{len(problems)} problem(s)')
    return 1 if problems else 0

if __name__ == '__main__':
    sys.exit(main())

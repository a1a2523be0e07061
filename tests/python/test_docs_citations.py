"""Every citation `docs/FILE.md §Heading` in the sources, scripts, README, docs and the report template names a file
of docs/ and a heading (any level) of that file: the repository stands alone (docs/README.md)."""
import re

from conftest import ROOT

CITE = re.compile(r'docs/([a-z0-9-]+\.md)(?:\s+§\s?([A-Z][^,;:)`\'"\n]*?)(?=[,;:)`\'"\n]|\s[—-]|\s(?:and|or|for|of|in|on|with|from)\s|\.\s|\.$|$))?')
FOLDERS = ('model', 'algo', 'float', 'exact', 'oracle', 'peers', 'harness', 'fuzz', 'report', 'gate', 'cli',
           'support', 'scripts', 'tests', 'bench', 'docs', 'include', 'clients', 'examples', 'cmake')


def headings(md):
    return {h.strip() for h in re.findall(r'^#+\s+(.+)$', md, re.M)}


def citations():
    files = [ROOT / 'README.md'] + [p for f in FOLDERS for p in (ROOT / f).rglob('*')
                                    if p.is_file() and p.suffix in ('.cpp', '.hpp', '.h', '.inc', '.py', '.md', '.in',
                                                                    '.sh', '.cmake', '.toml', '.json', '.yml', '.txt')]
    for p in files:
        if p.name == 'test_docs_citations.py':
            continue
        text = p.read_text(errors='replace')
        for m in CITE.finditer(text):
            yield p.relative_to(ROOT).as_posix(), m.group(1), (m.group(2) or '').strip()


def test_every_docs_citation_resolves():
    docs = {p.name: headings(p.read_text()) for p in (ROOT / 'docs').glob('*.md')}
    bad = []
    seen = 0
    for where, name, heading in citations():
        seen += 1
        if name not in docs:
            bad.append((where, name, heading))
        elif heading and not any(h == heading or h.startswith(heading) or heading.startswith(h) for h in docs[name]):
            bad.append((where, name, heading))
    assert seen > 100
    assert not bad, bad


def test_the_check_catches_a_broken_citation():
    docs = {'faults.md': {'Contracts', 'Attribution'}}
    m = CITE.search('see docs/faults.md §Nonsense here')
    assert m and m.group(2).startswith('Nonsense') and not any(h.startswith('Nonsense') for h in docs['faults.md'])

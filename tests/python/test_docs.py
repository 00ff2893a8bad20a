"""The documentation stands alone: no dangling link, section cite or bibliography tag, no path
outside the repository, the generated variable tables of docs/interface.md up to date, and the
FMU's documentation/index.html right (version, escaping, conventions).

The reference checks read the repository only (fast); the index.html checks open the packed FMU.
"""

import html.parser
import pathlib
import re
import subprocess
import sys
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"

#: Text files whose cites and links are checked.
TEXT_SUFFIXES = {".md", ".rs", ".py", ".xml", ".toml", ".c", ".h", ".txt", ".html", ".yml", ".yaml", ".sh", ""}


def tracked():
    """The repository's tracked files (git), or every file outside target/ and .git/."""
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
        files = [ROOT / p for p in out.decode().split("\0") if p]
    except (OSError, subprocess.CalledProcessError):
        files = [p for p in ROOT.rglob("*") if p.is_file() and not {"target", ".git"} & set(p.relative_to(ROOT).parts)]
    return [p for p in files if p.is_file()]


def text_files():
    for p in tracked():
        if p.suffix in TEXT_SUFFIXES and p.stat().st_size < 2_000_000:
            try:
                yield p, p.read_text(encoding="utf-8")
            except UnicodeDecodeError:
                continue


def markdown_files():
    return [(p, t) for p, t in text_files() if p.suffix == ".md"]


def without_code(text):
    """Markdown text with fenced code blocks and inline code spans blanked out."""
    text = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
    return re.sub(r"`[^`\n]*`", "``", text)


def slug(heading):
    """The anchor GitHub gives a heading: lower case, punctuation dropped, spaces to '-'."""
    s = re.sub(r"<[^>]+>", "", heading).strip().lower()
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


def headings(path):
    text = re.sub(r"^```.*?^```", "", path.read_text(encoding="utf-8"), flags=re.S | re.M)
    return [m.group(1).strip() for m in re.finditer(r"^#{1,6}\s+(.+?)\s*#*\s*$", text, flags=re.M)]


def anchors(path):
    seen = {}
    out = set()
    for h in headings(path):
        s = slug(h)
        n = seen.get(s, 0)
        out.add(s if n == 0 else f"{s}-{n}")
        seen[s] = n + 1
    return out


def section_numbers(path):
    """{'2', '2.1', '6b', ...}: the numbers that open the headings of a page ('## 2.1 Title',
    '## 6b. Title', '### §3 Title')."""
    nums = set()
    for h in headings(path):
        m = re.match(r"§?\s*(\d+[a-z]?(?:\.\d+)*)\.?(\s|$)", h)
        if m:
            nums.add(m.group(1))
    return nums


LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def test_every_relative_link_in_markdown_resolves():
    bad = []
    for path, text in markdown_files():
        for target in LINK.findall(without_code(text)):
            if re.match(r"[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto:
                continue
            file_part, _, anchor = target.partition("#")
            dest = (path.parent / file_part).resolve() if file_part else path
            rel = path.relative_to(ROOT)
            if not dest.exists():
                bad.append(f"{rel}: link to {target}: {file_part} does not exist")
            elif ROOT not in dest.parents and dest != ROOT:
                bad.append(f"{rel}: link to {target} leaves the repository")
            elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
                bad.append(f"{rel}: link to {target}: no heading with anchor #{anchor} in {dest.relative_to(ROOT)}")
    assert not bad, "\n".join(bad)


#: `docs/algorithms.md §3.3`, `algorithms.md §9.5`, `docs/fmi-conformance.md §6b`, and the
#: `source` attribute form without the sign, `docs/algorithms.md 2.1`.
CITE = re.compile(r"((?:docs/)?(?:[a-z0-9-]+/)?[a-z0-9-]+\.md)(?:\]\(([^)#]*)[^)]*\))?,?\s+(§\s?)?(\d+[a-z]?(?:\.\d+)*)")
NAMED_CITE = re.compile(r"((?:docs/)?[a-z0-9-]+\.md) §([A-Z][A-Za-z]+)")


def cited_page(path, page):
    """The file a cite names: `docs/x.md` from the root; a bare `x.md` beside the citing page
    when that is under docs/, else in docs/."""
    if page.startswith("docs/"):
        return ROOT / page
    if DOCS in path.parents:
        return path.parent / page
    return DOCS / page


def test_every_section_cite_resolves():
    bad = []
    count = 0
    for path, text in text_files():
        if path.suffix not in {".md", ".rs", ".py", ".xml", ".c", ".toml"}:
            continue
        rel = path.relative_to(ROOT)
        for m in CITE.finditer(text):
            page, link, sign, number = m.group(1), m.group(2), m.group(3), m.group(4).rstrip(".")
            if not sign and not page.startswith("docs/"):
                continue  # "foo.md 3" without § is not a cite unless it names docs/
            if page in {"README.md"} and not sign:
                continue
            # a markdown link in code (tools/demo.py writes docs/*.md) is relative to docs/
            base = path.parent if path.suffix == ".md" else DOCS
            target = (base / link).resolve() if link else cited_page(path, page)
            count += 1
            if not target.exists():
                bad.append(f"{rel}: cites {page} §{number}: {target.relative_to(ROOT)} does not exist")
            elif number not in section_numbers(target):
                bad.append(f"{rel}: cites {page} §{number}: no heading numbered {number} in {target.relative_to(ROOT)}")
        for m in NAMED_CITE.finditer(text):
            page, name = m.groups()
            target = cited_page(path, page)
            count += 1
            if not target.exists() or not any(h.lower().startswith(name.lower()) for h in headings(target)):
                bad.append(f"{rel}: cites {page} §{name}: no such heading")
    assert count > 100, f"only {count} cites found: the pattern no longer matches the code's cites"
    assert not bad, "\n".join(bad)


def defined_tags():
    text = (DOCS / "references.md").read_text(encoding="utf-8")
    return set(re.findall(r"\*\*\\?\[([^\]]+?)\\?\]\*\*", text))


TAG = re.compile(r"\\?\[([A-Z][A-Za-z0-9+]{0,11})\\?\](?!\()")


def test_every_bibliography_tag_in_the_docs_is_defined():
    tags = defined_tags()
    assert "P" in tags, "docs/references.md must define [P]"
    bad = []
    for path, text in markdown_files():
        for tag in TAG.findall(without_code(text)):
            if tag not in tags:
                bad.append(f"{path.relative_to(ROOT)}: [{tag}] is not defined in docs/references.md")
    assert not bad, "\n".join(bad)


def test_no_path_outside_the_repository():
    forbidden = ["../" + "shared", "/" + "work/", "../" + "paper/"]
    bad = []
    for path, text in text_files():
        for i, line in enumerate(text.splitlines(), 1):
            for f in forbidden:
                if f in line:
                    bad.append(f"{path.relative_to(ROOT)}:{i}: {f!r}: {line.strip()[:100]}")
    assert not bad, "\n".join(bad)


def architecture_paths():
    """Every repository path named in backticks by docs/architecture.md: a `src/…`, `tests/…`,
    `tools/…`, `modelDescription/…`, `modeldesc/…` or `docs/…` token (a trailing `/` names a
    folder)."""
    text = (DOCS / "architecture.md").read_text(encoding="utf-8")
    prefixes = ("src/", "tests/", "tools/", "modelDescription/", "modeldesc/", "docs/", "presets/", "scenarios/")
    paths = set()
    for token in re.findall(r"`([^`\s]+)`", text):
        token = token.rstrip(",.;:")
        if token.startswith(prefixes) and "…" not in token and "NN" not in token and "my_algorithm" not in token:
            paths.add(token)
    return sorted(paths)


def test_architecture_md_names_only_files_that_exist():
    paths = architecture_paths()
    assert len(paths) >= 20, paths  # the walk-through names the rooms it walks through
    missing = [p for p in paths if not (ROOT / p).exists() or (p.endswith("/") and not (ROOT / p).is_dir())]
    assert not missing, f"docs/architecture.md names paths that do not exist: {missing}"


def test_the_variable_tables_of_interface_md_are_up_to_date():
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "interface_doc.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_every_variable_is_in_interface_md():
    import xml.etree.ElementTree as ET

    page = (DOCS / "interface.md").read_text(encoding="utf-8")
    names = [v.get("name") for f in sorted((ROOT / "modelDescription" / "variables").glob("*.xml"))
             for v in ET.parse(f).getroot() if isinstance(v.tag, str)]
    assert len(names) > 100
    missing = [n for n in names if f"| `{n}` |" not in page]
    assert not missing, missing


# ---------------------------------------------------------------------------------------------
# documentation/index.html of the packed FMU


class _Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.text = []
        self.headings = []
        self._in_h = False

    def handle_starttag(self, tag, attrs):
        self._in_h = tag in {"h1", "h2", "h3"}

    def handle_endtag(self, tag):
        self._in_h = False

    def handle_data(self, data):
        self.text.append(data)
        if self._in_h:
            self.headings.append(data.strip())


@pytest.fixture(scope="module")
def index_html(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        raw = z.read("documentation/index.html").decode("utf-8")
    page = _Page()
    page.feed(raw)
    return raw, page


def crate_version():
    m = re.search(r'^version\s*=\s*"([^"]+)"', (ROOT / "Cargo.toml").read_text(), flags=re.M)
    return m.group(1)


def test_index_html_shows_the_crate_version(index_html, model_description):
    raw, page = index_html
    text = " ".join(page.text)
    assert f"version {crate_version()}" in text
    assert model_description.version == crate_version()
    assert "version 1.0" not in text


def test_index_html_has_no_double_escapes(index_html):
    raw, page = index_html
    text = "".join(page.text)
    assert not re.search(r"&(amp|lt|gt|quot|apos|#\d+);", text), re.search(r".{30}&(amp|lt|gt|quot|apos|#\d+);.{30}", text)
    assert "driver's" in text


def test_index_html_has_the_conventions_of_interface_md(index_html):
    raw, page = index_html
    assert "Conventions" in page.headings
    text = " ".join(page.text)
    # the frame table and the sign rule, as written in docs/interface.md
    for phrase in ["iso8855", "aerospace", "right side down", "nose down", "nose up", "3-2-1"]:
        assert phrase in text, phrase
    assert "<svg" in raw, "the axes figure is embedded"


def test_index_html_lists_every_variable(index_html, model_description):
    raw, page = index_html
    text = set(t.strip() for t in page.text)
    missing = [v.name for v in model_description.modelVariables
               if v.name not in text and v.causality != "independent"]  # FMI 3.0's time is not declared by us
    assert not missing, missing

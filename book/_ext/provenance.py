"""Provenance one click away: the footer of every page names flexwing's version, the commit the
book was built from and the build date, and every inline literal that names a documented
flexwing object (``flexwing.present.figures.spanwise_performance(...)`` in a "Made by" line of a
caption) links to its entry in the API reference.

The commit is read from git when the build starts (``git rev-parse``), with "+ local changes"
when the work tree differs from it; the date is today's in UTC, or the one ``SOURCE_DATE_EPOCH``
gives (the reproducible-builds convention). Nothing here is typed by hand.

A literal becomes a link only when the Python domain holds an object of exactly that dotted
name (call arguments after the name are kept in the text), so a name the API does not document
stays a plain literal and the strict build never meets a dangling reference.
"""

import datetime
import os
import re
import subprocess
from pathlib import Path

from docutils import nodes

_NAME = re.compile(r"^(flexwing(?:\.[A-Za-z_][A-Za-z0-9_]*)+)(\(.*\))?$", re.S)


def _git(*args: str, cwd: Path) -> str:
    try:
        out = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True,
                             timeout=20, check=True)
    except (OSError, subprocess.SubprocessError):
        return ""
    return out.stdout.strip()


def build_facts(srcdir: Path) -> dict:
    """{"version", "commit", "dirty", "date"} of this build."""
    from flexwing import __version__

    commit = _git("rev-parse", "--short=10", "HEAD", cwd=srcdir)
    dirty = bool(_git("status", "--porcelain", "--untracked-files=no", cwd=srcdir))
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    when = (datetime.datetime.fromtimestamp(int(epoch), datetime.UTC) if epoch
            else datetime.datetime.now(datetime.UTC))
    return {"version": __version__, "commit": commit or "unknown (not a git checkout)",
            "dirty": dirty and bool(commit), "date": when.strftime("%Y-%m-%d")}


def footer_html(facts: dict) -> str:
    commit = facts["commit"] + (" + local changes" if facts["dirty"] else "")
    return (f'<p class="flexwing-provenance">Built with flexwing {facts["version"]} from commit '
            f'<code>{commit}</code> on {facts["date"]} (UTC).</p>')


def _bib(text: str) -> str:
    """Text for a BibTeX field: braces and TeX's special characters escaped."""
    for a, b in (("\\", r"\textbackslash{}"), ("{", r"\{"), ("}", r"\}"), ("&", r"\&"),
                 ("%", r"\%"), ("_", r"\_"), ("#", r"\#")):
        text = text.replace(a, b)
    return text


def _wrap(text: str, width: int = 78) -> str:
    """A long field value on several lines (BibTeX reads a line break as a space)."""
    import textwrap

    return "\n    ".join(textwrap.wrap(text, width, break_on_hyphens=False))


def citation_bibtex(facts: dict, root: Path) -> tuple[str, str]:
    """BibTeX for the book (from CITATION.cff, the one place its citation is written) and for
    each derived result of :data:`flexwing.registry.derivations.RESULTS` (one entry per
    result and its label), with this build's version and commit: (book entry, derivation
    entries)."""
    import yaml

    from flexwing.registry import derivations

    cff = yaml.safe_load((root / "CITATION.cff").read_text(encoding="utf-8"))
    who = " and ".join("{" + a["name"] + "}" if "name" in a else
                       f"{a['family-names']}, {a['given-names']}" for a in cff["authors"])
    year = str(cff.get("date-released", facts["date"]))[:4]
    version = f"version {cff['version']}, commit {facts['commit']}"
    book = (f"@software{{flexwing,\n  author = {{{who}}},\n"
            f"  title = {{{{{_wrap(_bib(cff['title']))}}}}},\n  version = {{{cff['version']}}},\n"
            f"  year = {{{year}}},\n  note = {{{version}; cite it with the paper}}\n}}\n")
    derivations.check_unique()
    out = []
    for r in derivations.RESULTS:
        label = r.label
        out.append(f"@misc{{flexwing-eq-{label},\n  author = {{{who}}},\n"
                   f"  title = {{{{{_bib(r.what[0].upper() + r.what[1:])}}}}},\n"
                   f"  howpublished = {{Derived in flexwing ({version}),\n"
                   f"    page `{r.chapter}', equation eq-{label}}},\n  year = {{{year}}}\n}}")
    return book, "\n\n".join(out) + "\n"


def _on_config_inited(app, config):
    facts = build_facts(Path(app.srcdir))
    generated = Path(app.srcdir) / "_generated"
    generated.mkdir(exist_ok=True)
    for name, bib in zip(("cite-book.bib", "cite-derivations.bib"),
                         citation_bibtex(facts, Path(app.srcdir).parent), strict=True):
        target = generated / name
        if not target.exists() or target.read_text(encoding="utf-8") != bib:
            target.write_text(bib, encoding="utf-8")
    options = dict(config.html_theme_options or {})
    options["extra_footer"] = footer_html(facts)
    config.html_theme_options = options
    config.html_context = {**(config.html_context or {}), "flexwing_build": facts}


def _on_doctree_resolved(app, doctree, docname):
    if app.builder.format != "html":
        return
    py = app.env.get_domain("py")
    for lit in list(doctree.findall(nodes.literal)):
        if isinstance(lit.parent, (nodes.reference, nodes.literal_block)):
            continue
        m = _NAME.match(lit.astext().strip())
        if not m or m.group(1) not in py.objects:
            continue
        entry = py.objects[m.group(1)]
        uri = app.builder.get_relative_uri(docname, entry.docname) + "#" + entry.node_id
        ref = nodes.reference("", "", internal=True, refuri=uri,
                              reftitle=f"{m.group(1)} in the API reference")
        lit.replace_self(ref)
        ref += lit


def setup(app):
    app.connect("config-inited", _on_config_inited)
    app.connect("doctree-resolved", _on_doctree_resolved)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

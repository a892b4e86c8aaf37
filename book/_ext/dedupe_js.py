"""Drop duplicate inline <script> blocks from the built pages.

With Jupyter Book 1.0.4, sphinx-thebe's inline configuration (``const THEBE_JS_URL = ...``) and
sphinx-togglebutton's are emitted twice in every page's head, and the second ``const``
declaration throws a JavaScript error. After the build, this keeps the first of identical
inline scripts in each HTML file.
"""

import re
from pathlib import Path

_INLINE = re.compile(r"[ \t]*<script>(?:(?!</script>).)*</script>\n?", re.S)


def dedupe_file(path: Path) -> bool:
    text = path.read_text(encoding="utf-8")
    seen = set()

    def keep_first(m):
        key = m.group(0).strip()
        if key in seen:
            return ""
        seen.add(key)
        return m.group(0)

    new = _INLINE.sub(keep_first, text)
    if new != text:
        path.write_text(new, encoding="utf-8")
        return True
    return False


def _build_finished(app, exc):
    if exc is None and app.builder.format == "html":
        for path in Path(app.outdir).rglob("*.html"):
            dedupe_file(path)


def setup(app):
    app.connect("build-finished", _build_finished)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

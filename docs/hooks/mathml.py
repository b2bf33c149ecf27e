"""mkdocs hook: the equations as MathML, rendered when the site is built.

``pymdownx.arithmatex`` (generic mode) keeps the TeX away from Markdown and wraps it in
``<span|div class="arithmatex">``; this hook replaces each wrapper's TeX with the MathML that
``latex2mathml`` makes of it. Browsers draw MathML natively, so the site loads no script for
its maths and nothing from outside."""

from __future__ import annotations

import html
import re

from latex2mathml.converter import convert

_WRAPPED = re.compile(r'<(span|div) class="arithmatex">(.*?)</\1>', re.S)


def _to_mathml(match: re.Match) -> str:
    tag, body = match.group(1), html.unescape(match.group(2)).strip()
    if body.startswith("\\(") and body.endswith("\\)"):
        tex, display = body[2:-2], "inline"
    elif body.startswith("\\[") and body.endswith("\\]"):
        tex, display = body[2:-2], "block"
    else:
        return match.group(0)
    return f'<{tag} class="arithmatex">{convert(tex.strip(), display=display)}</{tag}>'


def on_page_content(page_html: str, **_) -> str:
    return _WRAPPED.sub(_to_mathml, page_html)

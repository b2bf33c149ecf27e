"""The documentation site builds with ``mkdocs build --strict`` (every nav entry, internal link
and anchor resolves, every API reference renders), and the README's links point at files that
exist. Needs the ``docs`` extra: ``pip install -e ".[docs]"``."""

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def test_readme_links_resolve():
    text = (ROOT / "README.md").read_text()
    targets = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text)
    local = [t for t in targets if "://" not in t and not t.startswith("mailto:")]
    assert local, "the README links into the docs"
    missing = [t for t in local if not (ROOT / t).exists()]
    assert not missing, f"README links to missing files: {missing}"


def test_readme_is_short():
    assert len((ROOT / "README.md").read_text().splitlines()) <= 220


@pytest.mark.slow
def test_site_builds_strict(tmp_path):
    pytest.importorskip("mkdocs", reason="mkdocs is not installed (pip install -e '.[docs]')")
    pytest.importorskip("material", reason="mkdocs-material is not installed (pip install -e '.[docs]')")
    pytest.importorskip("mkdocstrings_handlers.python",
                        reason="mkdocstrings-python is not installed (pip install -e '.[docs]')")
    out = tmp_path / "site"
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-f", str(ROOT / "mkdocs.yml"),
                           "-d", str(out)], cwd=ROOT, env=env, capture_output=True, text=True, timeout=240)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    # the API reference rendered the objects, with the schemas' fields
    api = (out / "api" / "tphsmm" / "index.html").read_text()
    assert "TPHSMM" in api and "frame_importance" in api
    schemas = (out / "api" / "schemas" / "index.html").read_text()
    assert "SweepSpec" in schemas and "cut_at_fraction" in schemas
    # the equations are MathML made at build time, and nothing is loaded from outside at run time
    concepts = (out / "concepts" / "index.html").read_text()
    assert concepts.count("<math") >= 10 and "\\(" not in concepts
    for page in out.rglob("*.html"):
        html = page.read_text()
        assert "fonts.googleapis" not in html, page
        assert not re.search(r"<(?:script|link|img)[^>]+(?:src|href)=\"https?://", html), page

"""The house's rules, checked: layers and no import cycles (import-linter), no ``assert`` as an invariant, a reason
for every deferred import, a docstring for every package that says what it holds and what it may import."""

import ast
import importlib
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "gyrolab"
SOURCES = sorted(p for p in PACKAGE.rglob("*.py") if "__pycache__" not in p.parts)
LAYERS = ("cli", "teach", "present", "course", "mechanics", "core")
#: teach by subsystem: each a subpackage whose docstring says what it holds and what it may import
TEACH_SUBSYSTEMS = ("typed", "formats", "passes", "handout", "grading")


def test_import_linter_contracts_are_kept():
    """The contracts of pyproject.toml: the layers point down only, engines import no task/answer/erratum module,
    and no two modules of any package import each other (even indirectly)."""
    linter = pathlib.Path(sys.executable).with_name("lint-imports")
    proc = subprocess.run([str(linter), "--no-cache"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    assert "6 kept, 0 broken" in proc.stdout


def _imports_inside_functions(tree):
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for sub in ast.walk(node):
                if isinstance(sub, (ast.Import, ast.ImportFrom)):
                    yield sub


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_assert_statement_and_every_deferred_import_says_why(path):
    """``python -O`` removes asserts, so an invariant raises (gyrolab.core.invariants); an import inside a function only
    defers a heavy dependency, and its line says so (``# deferred: …``)."""
    source = path.read_text(encoding="utf-8")
    tree = ast.parse(source)
    asserts = [node.lineno for node in ast.walk(tree) if isinstance(node, ast.Assert)]
    assert not asserts, (
        f"{path.name}: assert on lines {asserts}; raise a named exception (gyrolab.core.invariants.check)"
    )
    lines = source.splitlines()
    silent = [node.lineno for node in _imports_inside_functions(tree) if "# deferred:" not in lines[node.lineno - 1]]
    assert not silent, f"{path.name}: imports inside functions without '# deferred: <reason>' on lines {silent}"


@pytest.mark.parametrize("layer", LAYERS)
def test_every_layer_says_what_it_holds_and_what_it_may_import(layer):
    doc = importlib.import_module(f"gyrolab.{layer}").__doc__ or ""
    assert len(doc.split()) > 30, f"gyrolab.{layer} needs a docstring that describes the layer"
    below = LAYERS[LAYERS.index(layer) + 1 :]
    assert "May import" in doc, f"gyrolab.{layer}'s docstring should say what it may import"
    for lower in below:
        assert f"gyrolab.{lower}" in doc, (
            f"gyrolab.{layer}'s docstring should name gyrolab.{lower} among what it may import"
        )


def test_every_module_of_the_library_is_in_a_layer():
    loose = [p.name for p in PACKAGE.glob("*.py") if p.name not in ("__init__.py", "__main__.py")]
    assert not loose, f"modules outside the layers: {loose}"


@pytest.mark.parametrize("subsystem", TEACH_SUBSYSTEMS)
def test_every_teaching_subsystem_says_what_it_holds_and_re_exports_nothing(subsystem):
    """gyrolab.teach by subsystem: each ``__init__`` is a docstring (what it holds, what it may import), no names."""
    package = importlib.import_module(f"gyrolab.teach.{subsystem}")
    doc = package.__doc__ or ""
    assert len(doc.split()) > 15 and "May import" in doc, (
        f"gyrolab.teach.{subsystem} needs a docstring: what it holds, what it may import"
    )
    tree = ast.parse(pathlib.Path(package.__file__).read_text(encoding="utf-8"))
    code = [node for node in tree.body if not (isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant))]
    assert not code, (
        f"gyrolab.teach.{subsystem}/__init__.py re-exports or runs code (line {code[0].lineno}); import from "
        "the modules"
    )

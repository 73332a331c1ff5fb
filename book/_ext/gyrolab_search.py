"""Search that understands Ukrainian: the book's search index and the search page stem words with one stemmer.

Sphinx 7.4 has no Ukrainian search language (``sphinx.search.languages``), so a page in ``uk`` is indexed as
English: «гіроскопа» and «гіроскоп» are different words.  Snowball has a Ukrainian stemmer, and the Python package
Sphinx already uses, ``snowballstemmer`` (pinned in requirements.txt), ships it as the generated module
``snowballstemmer.ukrainian_stemmer``.  A search language needs the same stemmer twice: in Python, to index the
pages, and in JavaScript, to stem what the reader types (``Stemmer`` in ``language_data.js``).  Sphinx ships
JavaScript stemmers only for its own languages, Snowball publishes its JavaScript stemmers on its web site, not in
a package registry, and the Snowball compiler's own sources for Ukrainian are newer in the package than in any
published repository snapshot; so the JavaScript is made here, at build time, from the very module the index uses:

* ``book/_ext/snowball_base.js`` ports the package's runtime (``basestemmer.py``, ``among.py``) line by line;
* :func:`python_to_js` translates the generated ``ukrainian_stemmer.py`` -- a small, regular subset of Python
  (assignments, ``if``/``while True``, ``try``/``except labN: pass`` for Snowball's failure jumps, calls of the
  runtime's methods, ``Among`` tables) -- statement by statement, and refuses anything outside that subset, so a
  new snowballstemmer that generates other code fails the build instead of searching wrongly.

tests/browser/test_search.py runs the translated stemmer in Chromium on every word of the book and compares it with
the Python one.
"""

from __future__ import annotations

import ast
import inspect
import json
import pathlib

from docutils import nodes
from snowballstemmer import ukrainian_stemmer
from sphinx.search import IndexBuilder, SearchLanguage

HERE = pathlib.Path(__file__).parent
RUNTIME_JS = HERE / "snowball_base.js"


class TranslationError(ValueError):
    """The generated Python stemmer holds a construct the translator does not know."""


_COMPARE = {ast.Eq: "===", ast.NotEq: "!==", ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">="}
_BINARY = {ast.Add: "+", ast.Sub: "-"}


class _Function:
    """Translates one method of the generated stemmer class."""

    def __init__(self, class_name: str, tables: set[str]):
        self.class_name = class_name
        self.tables = tables
        self.labels: list[tuple[str, str]] = []  # (Python exception class, JS label), innermost last
        self.counter = 0
        self.loops = 0

    # --- expressions
    def expr(self, node) -> str:
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool):
                return "true" if node.value else "false"
            if isinstance(node.value, (int, str)):
                return json.dumps(node.value, ensure_ascii=False)
            raise TranslationError(f"constant {node.value!r}")
        if isinstance(node, ast.Name):
            return node.id
        if isinstance(node, ast.Attribute):
            if isinstance(node.value, ast.Name) and node.value.id == "self":
                return f"this.{self._method_name(node.attr)}"
            if isinstance(node.value, ast.Name) and node.value.id == self.class_name and node.attr in self.tables:
                return node.attr
            raise TranslationError(f"attribute {ast.unparse(node)}")
        if isinstance(node, ast.Subscript):
            return f"{self.expr(node.value)}[{self.expr(node.slice)}]"
        if isinstance(node, ast.UnaryOp):
            if isinstance(node.op, ast.Not):
                return f"!({self.expr(node.operand)})"
            if isinstance(node.op, ast.USub):
                return f"-{self.expr(node.operand)}"
            raise TranslationError(f"unary {ast.unparse(node)}")
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            return f"({self.expr(node.left)} {_BINARY[type(node.op)]} {self.expr(node.right)})"
        if isinstance(node, ast.BoolOp):
            op = " || " if isinstance(node.op, ast.Or) else " && "
            return "(" + op.join(self.expr(v) for v in node.values) + ")"
        if isinstance(node, ast.Compare) and len(node.ops) == 1 and type(node.ops[0]) in _COMPARE:
            return f"({self.expr(node.left)} {_COMPARE[type(node.ops[0])]} {self.expr(node.comparators[0])})"
        if isinstance(node, ast.Call) and not node.keywords:
            if isinstance(node.func, ast.Name) and node.func.id == "len" and len(node.args) == 1:
                return f"{self.expr(node.args[0])}.length"
            if (
                isinstance(node.func, ast.Attribute)
                and isinstance(node.func.value, ast.Name)
                and node.func.value.id == "self"
            ):
                return f"{self.expr(node.func)}({', '.join(self.expr(a) for a in node.args)})"
        raise TranslationError(f"expression {ast.unparse(node)}")

    @staticmethod
    def _method_name(name: str) -> str:
        # Python mangles the private routines (``__r_x``); in JavaScript they are plain members
        return name.lstrip("_") if name.startswith("__") else name

    # --- statements
    def block(self, statements, indent: str) -> list[str]:
        lines = []
        for statement in statements:
            lines.extend(self.statement(statement, indent))
        return lines

    def statement(self, node, indent: str) -> list[str]:
        if isinstance(node, ast.Pass):
            return []
        if isinstance(node, ast.Expr):
            return [f"{indent}{self.expr(node.value)};"]
        if isinstance(node, ast.Assign) and len(node.targets) == 1:
            return [f"{indent}{self.expr(node.targets[0])} = {self.expr(node.value)};"]
        if isinstance(node, ast.AugAssign) and type(node.op) in _BINARY:
            return [f"{indent}{self.expr(node.target)} {_BINARY[type(node.op)]}= {self.expr(node.value)};"]
        if isinstance(node, ast.Return):
            return [f"{indent}return{'' if node.value is None else ' ' + self.expr(node.value)};"]
        if isinstance(node, ast.Break):
            if not self.loops:
                raise TranslationError("break outside a loop")
            return [f"{indent}break;"]
        if isinstance(node, ast.If):
            lines = [f"{indent}if ({self.expr(node.test)}) {{", *self.block(node.body, indent + "  ")]
            if node.orelse:
                lines.append(f"{indent}}} else {{")
                lines.extend(self.block(node.orelse, indent + "  "))
            return [*lines, f"{indent}}}"]
        if (
            isinstance(node, ast.While)
            and isinstance(node.test, ast.Constant)
            and node.test.value is True
            and not node.orelse
        ):
            self.loops += 1
            body = self.block(node.body, indent + "  ")
            self.loops -= 1
            return [f"{indent}while (true) {{", *body, f"{indent}}}"]
        if isinstance(node, ast.Try) and len(node.handlers) == 1 and not node.orelse and not node.finalbody:
            handler = node.handlers[0]
            if not (
                isinstance(handler.type, ast.Name)
                and handler.name is None
                and all(isinstance(s, ast.Pass) for s in handler.body)
            ):
                raise TranslationError(f"except clause {ast.unparse(handler)}")
            self.counter += 1
            label = f"{handler.type.id}_{self.counter}"
            self.labels.append((handler.type.id, label))
            body = self.block(node.body, indent + "  ")
            self.labels.pop()
            return [f"{indent}{label}: {{", *body, f"{indent}}}"]
        if isinstance(node, ast.Raise) and isinstance(node.exc, ast.Call) and isinstance(node.exc.func, ast.Name):
            name = node.exc.func.id
            for caught, label in reversed(self.labels):
                if caught == name:
                    return [f"{indent}break {label};"]
            raise TranslationError(f"raise {name} escapes its routine")
        raise TranslationError(f"statement {ast.unparse(node)}")

    def function(self, node: ast.FunctionDef) -> list[str]:
        if [a.arg for a in node.args.args] != ["self"] or node.decorator_list:
            raise TranslationError(f"method {node.name} takes arguments")
        local = sorted(
            {
                t.id
                for n in ast.walk(node)
                for t in getattr(n, "targets", [getattr(n, "target", None)])
                if isinstance(t, ast.Name)
            }
        )
        lines = [f"  this.{self._method_name(node.name)} = function () {{"]
        if local:
            lines.append(f"    let {', '.join(local)};")
        lines.extend(self.block(node.body, "    "))
        return [*lines, "  };"]


def _table(node, class_name: str) -> str:
    if isinstance(node, ast.Set) and all(isinstance(e, ast.Constant) and isinstance(e.value, str) for e in node.elts):
        return "new Set(" + json.dumps(sorted(e.value for e in node.elts), ensure_ascii=False) + ")"
    if isinstance(node, ast.Tuple) and all(isinstance(e, ast.Constant) and isinstance(e.value, str) for e in node.elts):
        return json.dumps([e.value for e in node.elts], ensure_ascii=False)
    if isinstance(node, ast.List):
        rows = []
        for element in node.elts:
            if not (
                isinstance(element, ast.Call)
                and isinstance(element.func, ast.Name)
                and element.func.id == "Among"
                and len(element.args) == 3
                and not element.keywords
            ):
                raise TranslationError(f"{class_name}: table row {ast.unparse(element)}")
            s, substring_i, result = (ast.literal_eval(a) for a in element.args)
            rows.append(f"new SnowballAmong({json.dumps(s, ensure_ascii=False)}, {substring_i}, {result})")
        return "[\n    " + ",\n    ".join(rows) + "\n  ]"
    raise TranslationError(f"{class_name}: class attribute {ast.unparse(node)[:60]}")


def python_to_js(source: str, class_name: str) -> str:
    """The JavaScript of a stemmer class that Snowball generated in Python, as a ``var Stemmer`` for Sphinx.

    The result needs ``book/_ext/snowball_base.js`` before it.  Anything but the generated subset raises
    :class:`TranslationError`.

    >>> js = python_to_js(inspect.getsource(ukrainian_stemmer), "UkrainianStemmer")
    >>> js.splitlines()[0]
    'var Stemmer = (function () {'
    """
    module = ast.parse(source)
    classes = [n for n in module.body if isinstance(n, ast.ClassDef) and n.name == class_name]
    if len(classes) != 1:
        raise TranslationError(f"no class {class_name} in the module")
    body = [n for n in classes[0].body if not (isinstance(n, ast.Expr) and isinstance(n.value, ast.Constant))]
    tables = {
        n.targets[0].id: n.value
        for n in body
        if isinstance(n, ast.Assign) and len(n.targets) == 1 and isinstance(n.targets[0], ast.Name)
    }
    methods = [n for n in body if isinstance(n, ast.FunctionDef)]
    if len(tables) + len(methods) != len(body) or "_stem" not in {m.name for m in methods}:
        raise TranslationError(f"{class_name}: a class body other than tables and methods")
    lines = ["var Stemmer = (function () {", f"  // {class_name}, translated from snowballstemmer's generated Python"]
    lines.extend(f"  const {name} = {_table(value, class_name)};" for name, value in tables.items())
    lines.append("  return function () {")
    lines.append("  SnowballBaseStemmer.call(this);")
    translator = _Function(class_name, set(tables))
    for method in methods:
        lines.extend(translator.function(method))
    lines.extend(["  };", "})();"])
    return "\n".join(lines) + "\n"


class SearchUkrainian(SearchLanguage):
    """Sphinx's search in Ukrainian: Snowball's Ukrainian stemmer in the index and, translated, in the browser."""

    lang = "uk"
    language_name = "Ukrainian"
    # Sphinx embeds this in language_data.js, which only the search page loads (book/_templates/layout.html)
    js_stemmer_code = RUNTIME_JS.read_text(encoding="utf-8") + python_to_js(
        inspect.getsource(ukrainian_stemmer), "UkrainianStemmer"
    )

    def init(self, options: dict[str, str]) -> None:
        self.stemmer = ukrainian_stemmer.UkrainianStemmer()

    def stem(self, word: str) -> str:
        return self.stemmer.stemWord(word.lower())


_collect_words = IndexBuilder._word_collector


def _words_outside_formulas(self, doctree):
    """Sphinx's word collector on a copy of the page without its formulas: a formula's TeX (``\\alpha``, ``\\cdot``,
    ``J_e``) is not a word of the page, and a search for «alpha» must not find the pages that typeset α.  Sphinx 7.4
    indexes every text node, math included, and offers no hook to skip a node kind, so its collector
    (``IndexBuilder._word_collector``) is wrapped; tests/audit reads the index's terms and tests/browser/test_search.py
    searches, so a Sphinx that changes this fails loudly."""
    pruned = doctree.deepcopy()
    for node in list(pruned.findall(lambda n: isinstance(n, (nodes.math, nodes.math_block)))):
        node.parent.remove(node)
    return _collect_words(self, pruned)


def setup(app):
    IndexBuilder._word_collector = _words_outside_formulas
    app.add_search_language(SearchUkrainian)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

"""What a reader must not find in the text gyrolab's views write: the defect kinds of issue 23, one detector each.

A view writes Markdown with TeX (the book), HTML (tables, errata cards) or plain text (its ``repr``, which nbval
compares and the command line prints).  :func:`reader_parts` splits any of them into what a reader reads as words
(*prose*) and what MathJax typesets (*math*); :func:`defects` runs every detector over both and returns
``(kind, excerpt)`` pairs.  ``tests/test_views_text.py`` runs them over every variant of every task; each kind has
a planted defect there that shows its detector fails.

The kinds, by what the reader meets:

* notation: a truth value for a formula (``\\text{False}``), TeX outside math (``\\xi_2``, ``A^{SP}``), Python or
  sympy syntax (``H*u_m**2``, ``sqrt(``, ``Derivative(``, ``-I*H``), a programmer's name (``theta_m``, an erratum's
  id ``A-2.12-1-theta_m``, a module or a file path), an English word;
* numbers: a decimal point or e-notation, a hyphen-minus before a number, a space between a number and °, ′, ″,
  ``×`` or ``÷`` for arithmetic, a unit in square brackets after a formula;
* grammar made by templates: a numeral and a noun that disagree, a lowercased proper name, a «key: key …»
  tautology, a chain of colons, double parentheses, a capital letter after a colon inside a sentence, a straight
  apostrophe, a spaced slash («після / до»), a word the editor corrected (:data:`EDITOR_WORDS`);
* structure: a Markdown table row with more cells than its header (a ``|`` left unescaped), a heading with nothing
  under it, a substitution that repeats its result («Ω = n = (3142) = 3142»).
"""

from __future__ import annotations

import html
import re

from gyrolab.core.notation.symbols import SYMBOLS
from gyrolab.core.notation.words import PHRASES, plural_category

__all__ = ["reader_parts", "defects", "KINDS"]

# --------------------------------------------------------------------- what a reader reads

#: Display and inline math of Markdown (MathJax's delimiters in the book).
_MATH = re.compile(r"\$\$(.+?)\$\$|(?<![\\$])\$([^$\n]+?)\$", re.S)
#: Where a formula stood in the prose: a character no detector reads as a letter, a digit or punctuation.
FORMULA = "\u2058"


def reader_parts(text: str, mime: str) -> tuple[str, list[str]]:
    """``(prose, [math, …])`` of an output: Markdown's ``$…$`` and ``$$…$$`` are math, an HTML's tags are dropped (a
    ``title`` tooltip is prose), plain text is all prose."""
    if mime == "text/html":
        titles = " ".join(html.unescape(t) for t in re.findall(r'title="([^"]*)"', text))
        body = re.sub(r"<(?:br|/p|/tr|/li|/dd|/dt|/h\d|/caption|/th|/td)\b[^>]*>", "\n", text)
        body = re.sub(
            r"<su[bp]>", "\u200b", body
        )  # a script is part of its symbol, not of a word: T<sub>o</sub> is no «To»
        body = re.sub(r"</?(?:sub|sup|b|i|small|a\b[^>]*)>", "", body)  # inline: part of the word they mark
        body = html.unescape(re.sub(r"<[^>]+>", " ", body))
        return body + "\n" + titles, []
    if mime != "text/markdown":
        return text, []
    math = [m.group(1) or m.group(2) for m in _MATH.finditer(text)]
    prose = _MATH.sub(FORMULA, text)
    prose = re.sub(r"<[^>]+>", "", prose)  # a link around an erratum's cause: the words stay
    prose = re.sub(r"(?<!\\)\*+", "", prose).replace("\\*", "*").replace("\\_", "_").replace("\\|", "|")
    return prose, math


# --------------------------------------------------------------------- the detectors


def _around(text: str, start: int, end: int, width: int = 25) -> str:
    return " ".join(text[max(0, start - width) : end + width].split())


_LETTER = r"[^\W\d_]"
_TRUTH = re.compile(r"(?<![A-Za-z_])(?:False|True|None|NaN|nan)(?![A-Za-z_])")
_TRUTH_TEX = re.compile(
    r"\\(?:text|mathrm|operatorname)\s*\{\s*(?:False|True|None|NaN|nan)\s*\}|^\s*(?:False|True|None|nan)\s*$"
)
_RAW_TEX = re.compile(
    r"\\[A-Za-z]+|\\[,;!{}]|(?:" + _LETTER + r"[′']?|\))[_^]\{[^{}\n]*\}|\{,\}|(?<![\w$])\$[^$\n]{1,80}\$"
)
_CODE = re.compile(
    r"(?<=[\w)\]])\s?\*\*\s?(?=[\w(\[-])"  # a power: u_m**2
    r"|(?<=[\w)\]′'])\*(?=[\w(\[])"  # a product: H*u_m, 2*H(t)
    r"|(?<=[\w)\]]) \* (?=[\w(\[])"
    r"|\b(?:sqrt|Derivative|Eq|Matrix|Function|Symbol|Rational|Float|Abs|atan2?|tan|asin|acos|log|array)\("
    r"|(?<![\w\\])I\*|\*I(?!\w)"  # sympy's imaginary unit
    r"|(?<![\w\\])\w*?_d?dot\b"  # a rate spelt for Python
    r"|(?<=[\w)\]])\^(?![{\s])"  # a caret power: 10^4, beta^*
    r"|(?<![\w\\-])(?:alpha|beta|gamma|delta|epsilon|varepsilon|zeta|theta|vartheta|kappa|lambda|rho|sigma|varphi|phi|psi|"
    r"omega|Omega|Delta|Phi)(?![\w(])"  # a Greek letter by its Python name
    r"|[=!<>]=(?!=)"
)
_ERRATUM_ID = re.compile(r"(?<![\w-])[ATD]-(?:\d+(?:\.\d+)*|[a-z]+)(?:-[\w.*^′]+)*(?<!\.)")
_PATH = re.compile(
    r"(?<![\w.])(?:gyrolab|sympy|numpy|scipy|pint)(?:[./][A-Za-z_][\w]*)+|(?<![\w/])[\w-]+\.(?:py|csv|ipynb)\b"
)
_SNAKE = re.compile(r"(?<![\w\\])(?=[\w′']*[A-Za-zΑ-Ωα-ωϑϕ])" + _LETTER + r"[\w′']*(?:_[\w′']+)+")
#: Latin words a page may print: the library's name, mathematics' functions, cited titles.
ALLOWED_WORDS = frozenset(
    {
        "gyrolab",
        "sin",
        "cos",
        "tg",
        "ctg",
        "arctg",
        "arcsin",
        "arccos",
        "exp",
        "ln",
        "max",
        "min",
        "det",
        "const",
        "IERS",
        "Conventions",
        "SI",
        "CSV",
        "HTML",
        "PDF",
    }
)
#: Titles of English-language sources the book cites, as published.
CITED = ("Explanatory Supplement to the Astronomical Almanac", "IERS Conventions")
_LATIN_WORD = re.compile(r"(?<![\w\\$-])[A-Za-z]+(?![\w(])")
_SHORT_ENGLISH = frozenset(
    "the and of to in is it for on or not no by at an as be are has all any can see per off set new via if so".split()
)
_DECIMAL = re.compile(r"(?<![\w.,])\d+\.\d+(?![\w.]|\.\d)")
_E_NOTATION = re.compile(r"(?<![\w.,])\d+(?:[.,]\d+)?[eE][-+]?\d+(?!\w)")
#: A dotted number that is a reference: an equation (2.18), (4.2*), (1.3.4, виправлено), (1.1 е)); a task, a section,
#: a figure after its word; a list of them; a section number of three parts; the epoch J2000.0.
_REFERENCE = [
    re.compile(r"\(\s*\d+(?:\.\d+)+\*?(?=\s*(?:\)|,|;|\*|\s[а-яєіїґ]\)))"),
    re.compile(
        r"(?:[Зз]адач\w*|[Рр]озділ\w*|\bп\.|§|[Рр]ис\.|[Тт]абл\w*|[Фф]ормул\w*|[Рр]івнян\w*|[Пп]овторю\w*|[Зз]ошит\w*)"
        r"[\s\u00a0]*\(?\d+(?:\.\d+)+\*?(?:\s*(?:,|і|та|–|—|й)\s*\(?\d+(?:\.\d+)+\*?\)?)*"
    ),
    re.compile(r"\b\d+\.\d+\.\d+\b"),
    re.compile(r"\bJ2000\.0\b"),
    re.compile(r"^\s*\d+\.\d+\*?(?=\s)", re.M),  # a line that begins with a task's number (the command line's list)
    re.compile(r"(?<=\|)\s*\d+\.\d+\*?\s*(?=\|)"),  # a table's cell that holds a task's number
]
_HYPHEN_MINUS = re.compile(r"(?<![\w)\]}.,/^'\"’-])-(?=\d)")
_DEGREE_SPACE = re.compile(r"\d[ \u00a0]+[°′″](?!\w)")
_DEGREE_SPACE_TEX = re.compile(r"\\ \\text\{[°′″]\}|\\ \^\\circ|\\,\^\{?\\circ")
_TIMES = re.compile(r"×[ \u00a0]*(?=[\d−-])|(?<=\d)[ \u00a0]*×|÷")
_TIMES_TEX = re.compile(r"\\times[ ]*(?=\d|10\^)|\\div\b")
_UNIT_BRACKETS = re.compile(r"\[\s*(?:[а-яєіїґА-ЯЄІЇҐ°′″]|\\text\{[а-яєіїґ°′″])")
_PHRASE_FORMS = {form: (key, i) for key, forms in PHRASES.items() for i, form in enumerate(forms)}
_COUNTED = re.compile(
    r"(?<![\w.,/·×^*−-])(\d{1,3}(?:[ \u00a0]\d{3})+|\d+)(,\d+)?[ \u00a0]+("
    + "|".join(sorted((re.escape(f) for f in _PHRASE_FORMS), key=len, reverse=True))
    + r")(?![\w(])"
)
#: A count a noun does not follow in the nominative: after a preposition that governs a case, or a label («варіант 5»).
_NOT_A_COUNT = re.compile(
    r"(?:\b(?:з|із|зі|для|до|від|без|після|серед|крім|замість|щодо|понад|по|на|у|в|близько|біля|коло)|[Вв]аріант\w*|[Зз]адач\w*|"
    r"[Рр]ис\.|№|[Рр]ядк\w*|[Сс]товпц\w*|[Кк]рок\w*)[\s\u00a0]*$"
)
_BRACKETED_ENDING = re.compile(r"(?<![\w])[а-яєіїґ’]{3,}\((?:и|і|ів|а|ок|ей|ь|я|у)\)")
PROPER_NAMES = (
    "лагранж лагранжа ейлер ейлера ішлинського жильбер жильбера резаля шулер шулера коріоліса кеплера крилова "
    "магнуса булгакова дорманда прінса меркурій венера марс юпітер сатурн нептун"
).split()
_PROPER = re.compile(r"(?<![\w\-])(?:" + "|".join(sorted(PROPER_NAMES, key=len, reverse=True)) + r")(?!\w)")
_TAUTOLOGY = re.compile(
    r"(?<!\w)(" + _LETTER + r"{4,})\w*:[ \u00a0]+(?:(?:не|це|за|для|у|в|й|і|з)\s+)*(" + _LETTER + r"{4,})", re.I
)
_COLON_CHAIN = re.compile(r":[ \u00a0][^:\n.;|—–«»]*[^\W\d)]?:(?:[ \u00a0]|$)", re.M)
#: A remark in brackets that ends in another one («(прискорення сили тяжіння (Місяць))»); brackets nested in a
#: formula («arctg(V/(Rω cos φ))», «√((a + b)c)») are the formula's.
_NESTED_REMARK = re.compile(r"\([^()]*[а-яіїєґ][^()]*\([^()]*\)\s*\)")


def _doubled_brackets(text: str) -> list[tuple[int, int]]:
    """Brackets doubled around one group, «sin((0,89 рад))», «2/((s² + 1))» — an opening bracket right after an opening
    one whose pair closes right before the other's — and nested remarks."""
    pairs, open_at = set(), []
    for position, character in enumerate(text):
        if character == "(":
            open_at.append(position)
        if character == ")" and open_at:
            pairs.add((open_at.pop(), position))
    doubled = [(a, b + 1) for a, b in pairs if (a + 1, b - 1) in pairs]
    return doubled + [m.span() for m in _NESTED_REMARK.finditer(text)]


_DOUBLE_PARENTHESES_TEX = re.compile(r"\\left\(\s*\\left\(")
_CAPITAL_AFTER_COLON = re.compile(r"(?<=\w):[ \u00a0]+(?:Зменшиться|Збільшиться|Не зміниться|Залишиться|Так|Ні)\b")
_STRAIGHT_APOSTROPHE = re.compile(r"(?<=[а-яєіїґА-ЯЄІЇҐ])'(?=[а-яєіїґА-ЯЄІЇҐ])")
_SPACED_SLASH = re.compile(r"(?<=[а-яєіїґ])[ \u00a0]/[ \u00a0](?=[а-яєіїґ])")
#: Words and turns of phrase the editor's review corrected in what gyrolab writes: the wrong form → why.
EDITOR_WORDS = {
    r"\bстан\b": "T26: «висновок»",
    r"\bколонк\w*": "T9: «стовпець»",
    r"\bмод[аіиу]\b|\bмоді\b": "C13: «власна форма коливань»",
    r"[Вв]ихід гіротахометра|[Кк]вазістатичний вихід": "C14: «показ»",
    r"[Сс]итуаці\w*": "R11: «умови моделювання»",
    r"\(звідки\)": "R11: «обґрунтування»",
    r"прискорення сили тяжіння": "T3: «прискорення вільного падіння»",
    r"подвійн\w+ кінетичн\w+ енергі": "T5: «подвоєна»",
    r"частка в": "T6: «коефіцієнт κ у …»",
    r"обігу орбіти": "T12: «орбітальний період»",
    r"\bнапрямок\b|\bнапрямку\b(?! руху)": "T11: «напрям»",
    r"функці\w+-доказ\w*": "C15: «перевірна функція»",
    r"похибкою менше за": "G14: «меншою за»",
    r"\b0 збігаються": "G22: «жодна не збігається»",
    r"самою собою|сама собою": "U6: «внутрішня узгодженість»",
    r"малий параметр не малий": "U9",
    r"Де в зошиті: —": "U12: «у зошиті не розглянуто»",
    r"[Вв]аріант: варіант": "R6",
    (
        r"(?i)(?<=[бвгґджзклмнпрстфхцчшщ]) (?:в|вздовж|вгору|вниз|вперед) "
        r"(?=[бвгґджзклмнпрстфхцчшщ])"
    ): "G20: у між приголосними",
    r"[А-ЯІЇЄҐ][а-яіїєґ’]+ (?:[а-яіїєґ]+ )?(?:лагранжа|жильбера|ейлера)": "G18",
    r"\bвиходять з рівнянь": "C12",
    r"\bмусить\b": "C20: «має», «повинен»",
    r"\bтримає\b": "R3",
    r"об/хв → рад/с": "Ty25: «під час переведення об/хв у рад/с»",
    r"\bпри (?:повороті|вібрації|записі|циркуляції)": "C11: «під час», «у разі»",
}
_EDITOR = [(re.compile(pattern), why) for pattern, why in EDITOR_WORDS.items()]
#: A substitution that shows one value and repeats it as the result: ``= \left(0{,}6667\right) = 0{,}6667``.
_ECHO_TEX = re.compile(r"=\s*\\left\(([^()]*?)\\right\)\s*=\s*\1\s*(?:$|\\quad)")
_EMPTY_HEADING = re.compile(r"(?:^|\n)\*?(?:Дано|Розв’язання|Висновки):\*?[ \t]*\n[ \t]*(?:\n[ \t]*)*(?:\*|\Z)")


def _table_rows(markdown: str) -> list[str]:
    """Markdown table rows whose cell count differs from their header's (a ``|`` inside a cell not escaped)."""
    found, columns = [], None
    for line in markdown.splitlines():
        if not line.startswith("|"):
            columns = None
            continue
        cells = len(re.split(r"(?<!\\)\|", line.strip())) - 2
        if columns is None:
            columns = cells
        elif cells != columns:
            found.append(line[:60])
    return found


def _numeral_disagreements(prose: str) -> list[tuple[int, int]]:
    spans = [m.span() for m in _BRACKETED_ENDING.finditer(prose)]
    for m in _COUNTED.finditer(prose):
        if _NOT_A_COUNT.search(prose[max(0, m.start() - 20) : m.start()]):
            continue
        written = m.group(1) + (m.group(2) or "")
        key, _ = _PHRASE_FORMS[m.group(3)]
        wanted = PHRASES[key][("one", "few", "many", "other").index(plural_category(written))]
        if m.group(3) != wanted and not (key in ("доба",) and m.group(3) == "діб" and wanted == "діб"):
            spans.append(m.span())
    return spans


#: The plain-text forms of the table of symbols: symbols, not English words.
SYMBOL_TEXTS = frozenset(s.text for s in SYMBOLS.values())


def _english(prose: str) -> list[tuple[int, int]]:
    for title in CITED:
        prose = prose.replace(title, " " * len(title))
    spans = []
    for m in _LATIN_WORD.finditer(prose):
        word = m.group(0)
        if word in ALLOWED_WORDS or word in SYMBOL_TEXTS:  # Mgyr: M_gyr in text, a symbol of the table
            continue
        if (
            (len(word) >= 4 and re.search(r"[aeiouy]", word) and not word.isupper())
            or word.lower() in _SHORT_ENGLISH
            and len(word) > 1
        ):
            spans.append(m.span())
    return spans


def _decimals(text: str) -> list[tuple[int, int]]:
    for pattern in _REFERENCE:
        text = pattern.sub(lambda m: " " * len(m.group(0)), text)
    return [m.span() for m in _DECIMAL.finditer(text)] + [m.span() for m in _E_NOTATION.finditer(text)]


def _prose_defects(prose: str) -> list[tuple[str, str]]:
    found = []

    def add(kind, spans):
        found.extend((kind, _around(prose, a, b)) for a, b in spans)

    add("truth-value", [m.span() for m in _TRUTH.finditer(prose)])
    add("raw-tex", [m.span() for m in _RAW_TEX.finditer(prose)])
    add("code-syntax", [m.span() for m in _CODE.finditer(prose)])
    ids = [m.span() for m in _ERRATUM_ID.finditer(prose)] + [m.span() for m in _PATH.finditer(prose)]
    add(
        "identifier",
        ids
        + [
            m.span()
            for m in _SNAKE.finditer(prose)
            if not m.group(0).isupper() and not any(a <= m.start() < b for a, b in ids)
        ],
    )
    add("english", _english(prose))
    add("decimal-point", _decimals(prose))
    add("hyphen-minus", [m.span() for m in _HYPHEN_MINUS.finditer(prose)])
    add("degree-space", [m.span() for m in _DEGREE_SPACE.finditer(prose)])
    add("times-sign", [m.span() for m in _TIMES.finditer(prose)])
    add("unit-brackets", [m.span() for m in _UNIT_BRACKETS.finditer(prose)])
    add("numeral-agreement", _numeral_disagreements(prose))
    add("proper-name-case", [m.span() for m in _PROPER.finditer(prose)])
    add("tautology", [m.span() for m in _TAUTOLOGY.finditer(prose) if m.group(1)[:4].lower() == m.group(2)[:4].lower()])
    add("colon-chain", [m.span() for m in _COLON_CHAIN.finditer(prose)])
    add("double-parentheses", _doubled_brackets(prose))
    add("capital-after-colon", [m.span() for m in _CAPITAL_AFTER_COLON.finditer(prose)])
    add("straight-apostrophe", [m.span() for m in _STRAIGHT_APOSTROPHE.finditer(prose)])
    add("spaced-slash", [m.span() for m in _SPACED_SLASH.finditer(prose)])
    for pattern, why in _EDITOR:
        found += [("editor-word", f"{why}: {_around(prose, *m.span())}") for m in pattern.finditer(prose)]
    return found


def _math_defects(tex: str) -> list[tuple[str, str]]:
    found = []

    def add(kind, spans):
        found.extend((kind, _around(tex, a, b)) for a, b in spans)

    add("truth-value", [m.span() for m in _TRUTH_TEX.finditer(tex)])
    add(
        "code-syntax",
        [m.span() for m in re.finditer(r"\*\*|\\operatorname\{(?:sqrt|Derivative|tan|atan)\}|\bDerivative\b", tex)],
    )
    words = " ".join(re.findall(r"\\(?:text|mathrm|operatorname)\{([^{}]*)\}", tex))
    add("identifier", [m.span() for m in _SNAKE.finditer(words.replace("\\_", "_"))])
    add("decimal-point", _decimals(re.sub(r"\\[A-Za-z]+", " ", tex)))
    add("degree-space", [m.span() for m in _DEGREE_SPACE_TEX.finditer(tex)])
    add("times-sign", [m.span() for m in _TIMES_TEX.finditer(tex)])
    add("unit-brackets", [m.span() for m in _UNIT_BRACKETS.finditer(tex)])
    add("double-parentheses", [m.span() for m in _DOUBLE_PARENTHESES_TEX.finditer(tex)])
    add("echo", [m.span() for m in _ECHO_TEX.finditer(tex)])
    return [(kind, f"${excerpt}$") for kind, excerpt in found]


def defects(text: str, mime: str = "text/plain") -> list[tuple[str, str]]:
    """Every defect a reader would meet in ``text`` (an output of ``mime``), as ``(kind, excerpt)``."""
    prose, math = reader_parts(text, mime)
    found = _prose_defects(prose)
    for tex in math:
        found += _math_defects(tex)
    if mime == "text/markdown":
        found += [("table-cells", row) for row in _table_rows(text)]
        found += [("empty-heading", _around(text, *m.span())) for m in _EMPTY_HEADING.finditer(text)]
    return found


KINDS = (
    "truth-value",
    "raw-tex",
    "code-syntax",
    "identifier",
    "english",
    "decimal-point",
    "hyphen-minus",
    "degree-space",
    "times-sign",
    "unit-brackets",
    "numeral-agreement",
    "proper-name-case",
    "tautology",
    "colon-chain",
    "double-parentheses",
    "capital-after-colon",
    "straight-apostrophe",
    "spaced-slash",
    "editor-word",
    "echo",
    "table-cells",
    "empty-heading",
)

"""The frame of every document a teacher or a student gets: the course's name, the student's fields, Markdown
escaping, the HTML page.

The sheets, the key, the personal notebooks and the gradebook name the course and the student the same way and
share one page style, so these live here, below handing out and grading alike.

Examples
--------
>>> print(html_page("Ключ", "<p>x</p>").splitlines()[4])
<title>Ключ</title>
"""

from __future__ import annotations

import html as _html
import re

__all__ = ["COURSE_UK", "student_fields", "markdown_escape", "html_page", "html_page_halves"]

#: The course's name, as the documents print it inside «».
COURSE_UK = "Основи теорії чутливих елементів систем орієнтації"


def student_fields(name: str, sid: str) -> list[tuple[str, str]]:
    """How a sheet, a notebook and a feedback name their student: «ПІБ» and «ID», whichever the group list has
    (a neutral word, whoever the student is: not «Студент:» for a woman).

    >>> student_fields("Коваленко Олена Петрівна", "KV-01"), student_fields("", "KV-02")
    ([('ПІБ', 'Коваленко Олена Петрівна'), ('ID', 'KV-01')], [('ID', 'KV-02')])
    """
    return [(field, value) for field, value in (("ПІБ", name), ("ID", sid)) if value]


_MD_SPECIAL = re.compile(r"([\\`*_\[\]<>$|~&#])")


def markdown_escape(text: str) -> str:
    r"""``text`` with Markdown's (and Jupyter's ``$``) special characters backslash-escaped.

    >>> markdown_escape("<b>*Ann*</b> $x$")
    '\\<b\\>\\*Ann\\*\\</b\\> \\$x\\$'
    """
    return _MD_SPECIAL.sub(r"\\\1", text)


_CSS = """
body { font-family: "DejaVu Sans", Arial, sans-serif; max-width: 52em; margin: 2em auto; line-height: 1.4; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 1.4em; }
table { border-collapse: collapse; } \
td, th { border: 1px solid #999; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }
.sheet { page-break-after: always; } .sheet:last-child { page-break-after: auto; }
.erratum { color: #a00; } code { white-space: pre-wrap; }
"""


def html_page(title: str, body: str = "") -> str:
    """A standalone HTML page (UTF-8, Ukrainian) around ``body``, with the sheets' and the key's style."""
    return (
        '<!DOCTYPE html>\n<html lang="uk">\n<head>\n<meta charset="utf-8">\n'
        f"<title>{_html.escape(title)}</title>\n<style>{_CSS}</style>\n</head>\n<body>\n{body}\n</body>\n</html>\n"
    )


def html_page_halves(title: str) -> tuple[str, str]:
    """The page before and after its body, for a page written piece by piece.

    >>> head, tail = html_page_halves("T")
    >>> head + "<p>x</p>" + tail == html_page("T", "<p>x</p>")
    True
    """
    page = html_page(title, "\0")
    head, tail = page.split("\0")
    return head, tail

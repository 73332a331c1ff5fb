"""What a reader calls each answer (gyrolab.present.captions, Answer.caption): Ukrainian words,
the symbol in Unicode and the unit, never an internal name — in the self-check's dropdown and in the teacher's answer
key (issue 18, item 3)."""

import html
import re

import pytest
import sympy as sp

from gyrolab import all_tasks, get_task
from gyrolab.core.notation.tex import FORBIDDEN, SUBSCRIPT_CHARACTERS, html_text, plain_text
from gyrolab.core.task import Solution, Task
from gyrolab.present.captions import caption, element_label, variant_label
from gyrolab.teach.formats.group import parse_group
from gyrolab.teach.handout.assign import assign_variants
from gyrolab.teach.handout.key import key_csv, key_html, key_rows
from gyrolab.teach.selfcheck import SelfCheck
from gyrolab.teach.typed.answers import Answer, solution_answers
from gyrolab.teach.typed.key import checkable_answers

CYRILLIC = re.compile(r"[а-яіїєґ]", re.IGNORECASE)
#: Latin words a caption may hold: the functions of a direction cosine (cos(ξ, y), cos²β).
LATIN_WORDS = {"cos", "sin"}


def every_variant():
    return [(t.id, v) for t in all_tasks() for v in t.variants]


def shown_symbol(a: Answer) -> str:
    return plain_text(f"${a.symbol}$") if a.symbol else ""


def as_a_word(name: str, text: str) -> bool:
    return re.search(rf"(?<![\w\[\]]){re.escape(name)}(?![\w\[\]])", text) is not None


@pytest.mark.parametrize("task_id, variant", every_variant())
def test_every_caption_is_ukrainian_plain_text_without_internal_names(task_id, variant):
    answers = checkable_answers(task_id, variant)
    captions = [a.caption for a in answers]
    for a, text in zip(answers, captions):
        where = (task_id, variant, a.name, text)
        assert text.strip() and CYRILLIC.search(text), where
        assert not FORBIDDEN & set(text), where
        # the name may show only as the book's symbol itself (T, J, f), never as an identifier (theta_m, dcm[1,2])
        if a.name != shown_symbol(a):
            assert not as_a_word(a.name, text), where
        assert set(re.findall(r"[A-Za-z]{3,}", text)) <= LATIN_WORDS, where
        assert not text.startswith("вираз "), f"{where}: a symbolic result the captions' vocabulary does not know"
        visible = html.unescape(re.sub(r"</?su[bp]>", "", a.caption_html))
        assert not FORBIDDEN & set(visible) and "<" not in visible, (where, a.caption_html)
    assert len(set(captions)) == len(captions), f"{task_id} variant {variant}: captions repeat: {captions}"


def test_no_variant_label_glues_a_subscript_unicode_cannot_write():
    """A switch's option is plain text: a subscript without a Unicode form would be glued to its letter («вісь xc»
    read as a name of two letters, the reader's review of 2.5), so a label says what the script meant instead."""
    glued = [
        (t.id, v, t.variant_labels[v])
        for t in all_tasks()
        for v in t.variants
        if v in t.variant_labels
        for script in re.findall(r"<sub>(.*?)</sub>", html_text(t.variant_labels[v]))
        if not set(script) <= SUBSCRIPT_CHARACTERS
    ]
    assert glued == []
    assert variant_label(get_task("2.5"), "1") == "1: вертикальна — вісь x основи"
    assert get_task("2.6").check_variant("1: вертикальна вісь xc") == "1"  # the label shown before still names it


# --------------------------------------------------------------------- the dropdown


def dropdown(task_id, variant):
    return [text for text, _ in SelfCheck(task_id, variant=variant).quantity_box.options]


def test_the_dropdown_of_task_1_1():
    assert dropdown("1.1", "earth") == [
        "період маятника L = 1 м (Tₘ, с)",
        "момент інерції планети (J, кг·м²)",
        "власний кінетичний момент (H, кг·м²/с)",
        "кінетична енергія власного обертання (T, Дж)",
        "період низького супутника (Tc, хв)",
        "довжина маятника з періодом Tc (Lc, км)",
    ]


def test_the_dropdown_of_task_2_1():
    assert dropdown("2.1", "1") == [
        f"елемент ({i}, {j}) матриці напрямних косинусів (a{'₀₁₂₃'[i]}{'₀₁₂₃'[j]} = cos({row}, {col}))"
        for i, row in zip((1, 2, 3), "ξηζ")
        for j, col in zip((1, 2, 3), "xyz")
    ]
    assert dropdown("2.1", "1")[1] == "елемент (1, 2) матриці напрямних косинусів (a₁₂ = cos(ξ, y))"


def test_the_dropdown_of_task_2_2():
    assert dropdown("2.2", "1") == [
        "проєкція кутової швидкості ω на вісь ξ",
        "проєкція кутової швидкості ω на вісь η",
        "проєкція кутової швидкості ω на вісь ζ",
        "проєкція кутової швидкості ω на вісь ξ₂",
        "проєкція кутової швидкості ω на вісь η₂",
        "проєкція кутової швидкості ω на вісь ζ₂",
        "проєкція кутової швидкості ω на вісь x",
        "проєкція кутової швидкості ω на вісь y",
        "проєкція кутової швидкості ω на вісь z",
    ]


def test_the_dropdown_of_task_2_6():
    assert dropdown("2.6", "1") == [
        "кутова швидкість зовнішньої рамки на її осі, проєкція на вісь x₂",
        "кутова швидкість зовнішньої рамки на її осі, проєкція на вісь y₂",
        "кутова швидкість зовнішньої рамки на її осі, проєкція на вісь z₂",
        "кутова швидкість внутрішньої рамки на її осі, проєкція на вісь x₁",
        "кутова швидкість внутрішньої рамки на її осі, проєкція на вісь y₁",
        "кутова швидкість внутрішньої рамки на її осі, проєкція на вісь z₁",
        "кутова швидкість ротора на осі внутрішньої рамки, проєкція на вісь x₁",
        "кутова швидкість ротора на осі внутрішньої рамки, проєкція на вісь y₁",
        "кутова швидкість ротора на осі внутрішньої рамки, проєкція на вісь z₁",
    ]


def test_the_dropdown_of_task_2_7():
    options = dropdown("2.7", "1")
    assert options[:4] == [
        "координата x точки",
        "координата y точки",
        "координата z точки",
        "проєкція абсолютної швидкості точки на вісь x",
    ]
    assert options[6:8] == [
        "проєкція абсолютного прискорення точки на вісь x",
        "проєкція абсолютного прискорення точки на вісь y",
    ]
    assert options[10] == "проєкція відносної швидкості точки на вісь y"
    assert options[13] == "проєкція переносної швидкості точки на вісь y"
    assert options[15:] == [
        "проєкція відносного прискорення точки на вісь x",
        "проєкція відносного прискорення точки на вісь y",
        "проєкція відносного прискорення точки на вісь z",
        "проєкція переносного прискорення точки на вісь x",
        "проєкція переносного прискорення точки на вісь y",
        "проєкція переносного прискорення точки на вісь z",
        "проєкція коріолісового прискорення точки на вісь x",
        "проєкція коріолісового прискорення точки на вісь y",
        "проєкція коріолісового прискорення точки на вісь z",
    ]
    assert len(options) == 24


def test_the_dropdown_still_hands_the_checker_the_answers_name():
    box = SelfCheck("2.1", variant="1", quantity="dcm[1,2]")
    assert box.quantity_box.label == "елемент (1, 2) матриці напрямних косинусів (a₁₂ = cos(ξ, y))"
    box.text.value = "-sin(β)"
    assert box.result.ok


def test_one_caption_of_each_kind():
    first = {
        t: checkable_answers(t, get_task(t).variants[0])
        for t in ("2.12", "2.13", "2.15", "3.2", "3.6", "4.9", "4.13", "4.17")
    }
    assert [a.caption for a in first["2.12"]] == ["частота нутації (f, Гц)", "амплітуда нутації (ϑₘ, ″)"]
    assert first["2.13"][2].caption == "кутова швидкість прецесії (ωₚᵣ, °/год)"
    assert first["2.15"][0].caption == "період прецесії (Tвузл, р.)"  # T_node: the table of symbols' T_вузл
    captions = {a.name: a.caption for a in first["3.2"]}
    assert captions["Pi[2]"] == "потенціальна енергія, вертикальна вісь η (Π)"
    assert (
        captions["inertia_about_pole[1,2]"]
        == "елемент (1, 2) матриці моментів інерції відносно точки підвісу (осі x і y)"
    )
    assert captions["K[2][1]"] == "проєкція кінетичного моменту K на вісь ξ₂"
    assert first["3.6"][2].caption == "множник при cos²β у зведеному моменті інерції A (J₂)"
    assert first["4.9"][0].caption == "найбільша швидкість дрейфу за nₘ = 1 (ωдр, °/год)"
    assert first["4.13"][0].caption == "швидкість дрейфу (α̇′/α̇)"
    assert [a.caption for a in first["4.17"]] == [
        "застійна зона (тертя не залежить від навантаження), δ′/δ",
        "застійна зона (кулонове тертя), δ′/δ",
    ]


# --------------------------------------------------------------------- TeX to text


@pytest.mark.parametrize(
    "tex, plain, markup",
    [
        ("$T_c$", "Tc", "T<sub>c</sub>"),
        ("$T_m$", "Tₘ", "T<sub>m</sub>"),
        (r"$\omega_{pr}$", "ωₚᵣ", "ω<sub>pr</sub>"),
        (r"$\xi_2$, $x_c$", "ξ₂, xc", "ξ<sub>2</sub>, x<sub>c</sub>"),
        (r"${\omega_{1}}'/{\omega_{1}}$", "ω₁′/ω₁", "ω<sub>1</sub>′/ω<sub>1</sub>"),
        (r"$\beta^{*}$", "β*", "β<sup>*</sup>"),
        (r"$\alpha_{dot}$ $\alpha_{ddot}$ $\dot{\beta}$", "α̇ α̈ β̇", "α̇ α̈ β̇"),
        (r"$T_{node}$, $\delta_{coulomb}$", "T, δ", "T, δ"),
        (r"$R^2$, $10^{-5}$", "R², 10⁻⁵", "R<sup>2</sup>, 10<sup>−5</sup>"),
        (r"$\mathbf{H}\times\boldsymbol\omega$", "H×ω", "H×ω"),
        (r"$\tfrac43$, $\sqrt{R/g}$", "4/3, √(R/g)", "4/3, √(R/g)"),
        (r"$\foo x$", "foo x", "foo x"),
        ("n_m = 1 & <b>", "nₘ = 1 & <b>", "n<sub>m</sub> = 1 &amp; &lt;b&gt;"),
    ],
)
def test_tex_is_written_as_unicode_or_html(tex, plain, markup):
    assert plain_text(tex) == plain
    assert html_text(tex) == markup


def test_a_caption_has_only_the_parts_it_has():
    assert caption("напрям моменту") == "напрям моменту"
    assert caption("кінетична енергія", "T") == "кінетична енергія (T)"
    assert caption("x", "", "Дж") == "x (Дж)"
    assert caption("а <б>", r"\theta_m", "м", html=True) == "а &lt;б&gt; (θ<sub>m</sub>, м)"
    with pytest.raises(TypeError, match="a label must be a string"):
        plain_text(None)


def test_a_symbolic_result_the_vocabulary_does_not_know_is_named_by_its_place():
    a, b = sp.symbols("a b")
    solution = Solution("9.9", "1", (), (), {}, {}, {"mystery": sp.Matrix([a, b]), "T": a * b})
    task = Task("9.9", "Задача", ("1",), {"1": "варіант 1"}, lambda v, o=None: solution, ())
    assert element_label(solution.symbolic, ("mystery", ("component", 1))) is None
    assert [x.caption for x in solution_answers(task, solution)] == ["вираз 1", "вираз 2", "кінетична енергія (T)"]


# --------------------------------------------------------------------- the answer key

KEY_TASKS = ["1.1", "2.1", "2.2", "2.6", "2.7", "2.12", "2.13", "3.2", "3.3", "4.13", "4.17"]


@pytest.fixture(scope="module")
def assignment():
    return assign_variants(parse_group("name,id\nКоваль Анна,KV-01\nМельник Петро,KV-02\n"), KEY_TASKS, seed=3)


def leaked(text: str, answers) -> list[str]:
    """The internal names of ``answers`` that ``text`` holds as words (a name that is the book's symbol itself —
    T, J, f — is no leak; nor is an erratum's id, the errata list's reference: A-2.12-1-theta_m)."""
    for a in answers:
        if a.erratum_id:
            text = text.replace(a.erratum_id, "")
    return sorted({a.name for a in answers if a.name != shown_symbol(a) and as_a_word(a.name, text)})


def visible_html(page: str) -> str:
    """What a reader of the key's page sees, less our values of expressions (``<code>``: what a student types,
    ``alpha_dot*cos(beta)``)."""
    page = re.sub(r"<code>.*?</code>", "", page, flags=re.DOTALL)
    page = re.sub(r"<(style|script)\b.*?</\1>", "", page, flags=re.DOTALL)
    return html.unescape(re.sub(r"<[^>]+>", " ", page))


def visible_csv(text: str, answers) -> str:
    """The key's CSV less our values of expressions (the ``ours`` cells of those rows)."""
    expressions = {a.ours_text for a in answers if a.kind == "expression"}
    return "\n".join(
        cell for line in text.splitlines() for cell in line.split(";") if cell.strip("'\"") not in expressions
    )


def test_the_answer_key_names_no_answer_by_its_internal_name(assignment):
    answers = [r.answer for r in key_rows(assignment)]
    page, table = "".join(key_html(assignment)), "".join(key_csv(assignment))
    assert "theta_m" in {a.name for a in answers} and "dcm[1,2]" in {a.name for a in answers}
    assert leaked(visible_html(page), answers) == []
    assert leaked(visible_csv(table, answers), answers) == []
    assert "амплітуда нутації (ϑ<sub>m</sub>, ″)" in page and "амплітуда нутації (ϑₘ, ″)" in table
    assert (
        table.splitlines()[0]
        == "№;ПІБ;ID;задача;варіант;величина;наше значення;одиниця;у практикумі;помилка практикуму"
    )


def test_the_key_check_can_fail(assignment, monkeypatch):
    """A name planted where the caption goes is found."""
    answers = [r.answer for r in key_rows(assignment)]
    for attribute in ("caption", "caption_html"):
        own = Answer.__dict__[attribute].func
        monkeypatch.setattr(Answer, attribute, property(lambda a, own=own: a.name if a.name == "theta_m" else own(a)))
    assert leaked(visible_html("".join(key_html(assignment))), answers) == ["theta_m"]
    assert leaked(visible_csv("".join(key_csv(assignment)), answers), answers) == ["theta_m"]
    assert leaked("вираз dcm[1,2] і omega[3][1], theta_mx, T", answers) == ["dcm[1,2]", "omega[3][1]"]

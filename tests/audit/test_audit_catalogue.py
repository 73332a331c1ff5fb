"""The catalogue (tests/audit/catalogue.py): every kind fires on planted defects and stays
quiet on correct Ukrainian."""

from __future__ import annotations

import catalogue  # noqa: E402
import pytest
from catalogue import CONTEXTS, KINDS, NOUN_FORMS, audit, plural_category

#: (kind, context, text, what must be found): a planted defect of each kind, as the issue and the reviews quote them.
DEFECTS = [
    ("truth-value", "math", r"\text{False}", ["\\text{False}"]),
    ("truth-value", "math", " True ", ["True"]),
    ("truth-value", "math", r"\mathrm{None} = x", ["\\mathrm{None}"]),
    ("truth-value", "prose", "відповідь: None", ["None"]),
    ("truth-value", "cell", "nan", ["nan"]),
    ("raw-tex", "prose", r"Закон моментів в осях K (\xi_2 \eta_2 \zeta_2)", ["\\xi_2", "\\eta_2", "\\zeta_2"]),
    ("raw-tex", "prose", r"рівняння для \psi", ["\\psi"]),
    ("raw-tex", "prose", "довжина маятника з періодом $T_c$", ["$T_c$"]),
    ("raw-tex", "prose", "проєкції A^{SP}ᵀ·d(A^{SP}a_P)/dt", ["A^{SP}", "A^{SP}"]),
    ("raw-tex", "prose", r"M = 6{,}420 \cdot 10^{23}", ["{,}", "\\cdot", "10^{23}"]),
    ("raw-tex", "figure", r"кут \alpha, °", ["\\alpha"]),
    ("code-syntax", "prose", "|⟨Δu⟩| = H*u_m**2/(4*c)", ["*", "**", "*"]),
    ("code-syntax", "prose", "λ = -I*H/J_e", ["I*"]),
    ("code-syntax", "prose", "2*H(t)*cos(delta_2(t))*Derivative(delta_1(t), t)", ["*", "*", "*", "Derivative("]),
    ("code-syntax", "prose", "r_in/R = sqrt(10)/5", ["sqrt("]),
    ("code-syntax", "prose", "Eq(g*m, V_c**2*m/R)", ["Eq(", "*", "**", "*"]),
    ("code-syntax", "prose", "Matrix([[1, 0]])", ["Matrix("]),
    (
        "code-syntax",
        "prose",
        "alpha_dot = -J_1*a**2*tan(beta^*)/(2*H*cos(beta^*))",
        ["alpha_dot", "*", "**", "*", "tan(", "beta", "^", "*", "*", "beta", "^"],
    ),
    ("code-syntax", "prose", "atan(x) і 10^4 і newton * meter", ["atan(", "^", "*"]),
    ("code-syntax", "math", r"u_m**2", ["**"]),
    ("identifier", "prose", "картка A-2.12-1-theta_m", ["A-2.12-1-theta_m"]),
    (
        "identifier",
        "prose",
        "(D-saturn-density), T-sheet-GM-oscillation",
        ["D-saturn-density", "T-sheet-GM-oscillation"],
    ),
    ("identifier", "figure", "T-4.21", ["T-4.21"]),
    ("identifier", "prose", "кутова швидкість omega_pr, θ_m і j2_evidence", ["omega_pr", "θ_m", "j2_evidence"]),
    ("identifier", "prose", "дані: gyrolab/data/observed_values.csv", ["gyrolab/data/observed_values.csv"]),
    ("identifier", "code", "benchmarks/run.py", ["benchmarks/run.py"]),
    ("identifier", "code", "gyrolab.course.chapter4.formulas", ["gyrolab.course.chapter4.formulas"]),
    ("identifier", "prose", "вид ComparisonTable", ["ComparisonTable"]),
    ("identifier", "prose", "моменти J_OX, J_OY і M_X", ["J_OX", "J_OY", "M_X"]),
    ("identifier", "math", r"\text{theta\_m}", ["theta\\_m"]),
    (
        "english",
        "prose",
        "the result has dimension [mass] / [time] ** 2",
        ["the", "result", "has", "dimension", "mass", "time"],
    ),
    (
        "english",
        "prose",
        "прецесія: reproduced; РПР: not derivable; ГМ: differs",
        ["reproduced", "not", "derivable", "differs"],
    ),
    ("english", "prose", "Skip to main content", ["Skip", "to", "main", "content"]),
    ("english", "prose", "«833 hertz»; 12,5 newton meter", ["hertz", "newton", "meter"]),
    ("english", "cell", "no", ["no"]),
    ("english", "prose", "usage: ТЕКА GROUP --tasks", ["usage", "GROUP"]),
    ("english", "figure", "ω, rpm", ["rpm"]),
    ("english", "math", r"\text{reproduced}", ["reproduced"]),
    ("decimal-point", "prose", "J = 0.0005 кг·м²", ["0.0005"]),
    ("decimal-point", "prose", "γ = 6.673·10⁻¹¹ м³/(кг·с²)", ["6.673"]),
    ("decimal-point", "figure", "λ +2.0e-03", ["2.0e-03"]),
    ("decimal-point", "prose", "допуск 1e-4", ["1e-4"]),
    ("decimal-point", "figure", "0.00025", ["0.00025"]),
    ("decimal-point", "figure", "1.5", ["1.5"]),
    ("decimal-point", "prose", "надруковано 1.667 м/с²", ["1.667"]),
    ("decimal-point", "prose", "27.396 діб", ["27.396"]),
    ("decimal-point", "math", r"M = 6.420 \cdot 10^{23}", ["6.420"]),
    ("decimal-point", "cell", "2.578e4", ["2.578e4"]),
    ("decimal-point", "prose", "Δt = 0.001 с у задачі 2.12", ["0.001"]),
    ("decimal-point", "prose", "[ 2.9   0.25 -0.1 ]", ["2.9", "0.25", "0.1"]),
    ("hyphen-minus", "prose", "-2,02·10⁻¹¹", ["-2"]),
    ("hyphen-minus", "prose", "різниця -90,0 %", ["-9"]),
    ("hyphen-minus", "figure", "λ -1,2·10⁻¹⁰", ["-1"]),
    ("hyphen-minus", "prose", "(-0,01)", ["-0"]),
    ("numeral-agreement", "prose", "Задача 1.1: 54 надрукованих відповідей", ["54 надрукованих відповідей"]),
    ("numeral-agreement", "prose", "період маятника (T_m), 2 варіантів", ["2 варіантів"]),
    ("numeral-agreement", "prose", "спостережуваний період 25 772 років", ["25 772 років"]),
    ("numeral-agreement", "prose", "18,613 років", ["18,613 років"]),
    ("numeral-agreement", "prose", "близько 433\u00a0діб", []),  # after «близько» the genitive plural is right
    (
        "numeral-agreement",
        "prose",
        "Разом: 6 з 21 балів; для 1 студентів; з 5 бала",
        ["21 балів", "1 студентів", "5 бала"],
    ),
    ("numeral-agreement", "prose", "коливання 433 діб", ["433 діб"]),
    ("numeral-agreement", "prose", "Наше: зменшилася у 1,5 рази", ["1,5 рази"]),
    ("numeral-agreement", "prose", "збільшено у 7 рази", ["7 рази"]),
    ("numeral-agreement", "prose", "Без ідентифікатора: 3 студент(ів)", ["студент(ів)"]),
    ("numeral-agreement", "prose", "і ще 2 проблем(и) в цьому файлі", ["проблем(и)"]),
    ("numeral-agreement", "prose", "27,32 діб", ["27,32 діб"]),
    ("numeral-agreement", "prose", "1 варіантів, 5 задачі, 11 помилки", ["1 варіантів", "5 задачі", "11 помилки"]),
    ("proper-name-case", "prose", "Рівняння лагранжа другого роду", ["лагранжа"]),
    ("proper-name-case", "prose", "Рівняння жильбера; метод ейлера–ішлинського", ["жильбера", "ейлера", "ішлинського"]),
    (
        "proper-name-case",
        "prose",
        "осі резаля, період шулера, сила коріоліса, закон кеплера",
        ["резаля", "шулера", "коріоліса", "кеплера"],
    ),
    (
        "proper-name-case",
        "prose",
        "закон ньютона, форма булгакова, період чандлера",
        ["ньютона", "булгакова", "чандлера"],
    ),
]

#: Correct Ukrainian (and correct notation) that looks like a defect: no kind may fire.
NEAR_MISSES = [
    ("prose", "Задача 2.12, задачі 1.1, 2.12 і 2.16, (4.9), (4.2*), п. 1.3.4, рис. 2.8, табл. 4.2"),
    ("prose", "рівняння (2.20), (2.21) і розділ 2.5; задачі 2.1–2.7 та 4.11–4.18; з відповіді 2.14*"),
    ("prose", "2.13. До такого самого гіроскопа; 1.5: велосипед масою 4 кг"),
    ("prose", "−2,02·10⁻¹¹ і різниця −90,0 %; 1-2 рази, A-клас, КВ-01, ЛА-31"),
    ("prose", "2 варіанти, 54 надруковані відповіді, 21 варіант, 11 студентів, 3 студентки, 5 разів"),
    ("prose", "у 1,5 раза, 18,613 року, 27,32 доби, 1,38 раза, 25 772 роки, 433 доби"),
    ("prose", "1 з 2 відповідей, для 3 студентів, з 2 варіантів, варіант 5 задачі 2.12, у 3 варіантах, рядок 5 файлу"),
    ("prose", "з 21 бала, до 1,5 раза, від 2 до 4 секунд, без 1 відповіді, по 2 бали, між 3 варіантами"),
    ("prose", "рівняння Лагранжа, Жильбера, Ейлера–Ішлинського, осі Резаля, ньютонівська механіка, 5 ньютонів"),
    ("prose", "α̇ = −J₁a² tg β*/(2H cos β*); H = JΩ; ω₁ = mgl/H; sin φ, cos ψ, arctg x, ln 2, max"),
    ("prose", "Jₑ, θₘ, T꜀; mgl/H², HU, Rω, m·N; tg β, det A"),
    ("prose", "JupyterLab, Jupyter, MathJax, Moodle, CSV, PDF, HTML, SI, ID, JSON, gyrolab, Python"),
    ("prose", "**Дано:** ні; задача 4.19* і 4.20*; β*; x ≤ 2, y ≥ 3"),
    ("prose", "клавіші Home і End; JavaScript; (Explanatory Supplement to the Astronomical Almanac, 2012)"),
    ("prose", "файли key.csv і gradebook.html у теці для_викладача, GYROLAB_CACHE=off, 01_Коваль_Анна.md"),
    ("prose", "J2000.0; Python 3.11; (наприклад, 4.9)"),
    ("math", r"\xi_2 \eta_2 \zeta_2 + A^{SP} + 6{,}420 \cdot 10^{23} - 2 J_{e} \tag{4.9}"),
    ("math", r"\text{рад}/\text{с} + \dot{\alpha} \tan\beta"),
    ("code", "python -m gyrolab assign --tasks 1.1,2.12 --out ТЕКА; make pdf; book/"),
    ("cell", "-0,5"),
    ("cell", "6,077E+27"),
    ("figure", "−0,5"),
]


@pytest.mark.parametrize(
    "kind, context, text, expected", DEFECTS, ids=[f"{k}-{i}" for i, (k, *_) in enumerate(DEFECTS)]
)
def test_a_planted_defect_is_found(kind, context, text, expected):
    found = [f.match for f in audit(text, context) if f.kind == kind]
    assert found == expected


@pytest.mark.parametrize("context, text", NEAR_MISSES, ids=[f"near-{i}" for i in range(len(NEAR_MISSES))])
def test_correct_ukrainian_is_not_a_defect(context, text):
    assert [(f.kind, f.match) for f in audit(text, context)] == []


def test_every_kind_has_planted_defects_and_every_context_near_misses():
    assert {k for k, *_ in DEFECTS} == set(KINDS)
    assert {c for c, _ in NEAR_MISSES} | {"figure"} >= set(CONTEXTS)


def test_the_notation_kinds_claim_what_they_match():
    """An id is one identifier, not also a decimal and English words; TeX is raw TeX, not an identifier or English."""
    assert [(f.kind, f.match) for f in audit("A-2.12-1-theta_m і \\omega_{pr} і \\text{the}")] == [
        ("raw-tex", "\\omega_{pr}"),
        ("raw-tex", "\\text{the}"),
        ("identifier", "A-2.12-1-theta_m"),
    ]
    assert [f.kind for f in audit("T-4.21")] == ["identifier"]
    assert [f.kind for f in audit("4.21")] == []


def test_an_excerpt_shows_the_context():
    (f,) = audit("Перший рядок тексту. Задача 1.1: 54 надрукованих відповідей, 42 збігаються з нашими, 12 — помилки.")
    assert f.match == "54 надрукованих відповідей"
    assert f.excerpt.startswith("…") and "Задача 1.1: 54 надрукованих відповідей, 42 збігаються" in f.excerpt


def test_a_context_outside_the_list_is_refused():
    with pytest.raises(ValueError, match="context 'html': allowed are prose, math, code, cell, figure"):
        audit("x", "html")


@pytest.mark.parametrize(
    "numeral, category",
    [
        ("1", "one"),
        ("21", "one"),
        ("2", "few"),
        ("24", "few"),
        ("22 772", "few"),
        ("5", "many"),
        ("11", "many"),
        ("12", "many"),
        ("25 776", "many"),
        ("0", "many"),
        ("1,5", "other"),
        ("1,0", "other"),
        ("18,613", "other"),
    ],
)
def test_plural_categories_are_babels(numeral, category):
    assert plural_category(numeral) == category


def test_every_noun_has_its_four_forms():
    for lemma, forms in NOUN_FORMS.items():
        assert len(forms) == 4 and forms[0] == lemma and all(forms), lemma
    with pytest.raises(ValueError, match="not a numeral: 'два'"):
        plural_category("два")


@pytest.mark.parametrize("lemma", sorted(NOUN_FORMS))
def test_each_noun_agrees_with_one_few_many_and_a_fraction(lemma):
    one, few, many, other = NOUN_FORMS[lemma]
    right = f"1 {one}; 3 {few}; 5 {many}; 1,5 {other}"
    assert [f.match for f in audit(right) if f.kind == "numeral-agreement"] == []
    wrong = {"1": many, "3": many if many != few else one, "5": few if few != many else one, "1,5": many}
    for numeral, form in wrong.items():
        found = [f.match for f in audit(f"{numeral} {form}") if f.kind == "numeral-agreement"]
        assert found == [f"{numeral} {form}"], (lemma, numeral, form)


def test_a_quotation_of_a_printed_answer_keeps_the_books_grammar():
    """«Зменшиться у 1,5 рази» is how the practicum prints task 4.2's answer: the printed column quotes it; our own
    text must say «у 1,5 раза»."""
    assert "Зменшиться у 1,5 рази" in catalogue.printed_quotes()
    found = catalogue.numeral_agreement("практикум: Зменшиться у 1,5 рази; наше: у 2,5 рази")
    assert [f.match for f in found] == ["2,5 рази"]

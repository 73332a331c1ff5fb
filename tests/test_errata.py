import pytest

from gyrolab import get_task
from gyrolab.core.errata import answer_errata, text_errata
from gyrolab.core.units import magnitude_in
from gyrolab.course.errata import PROOFS, proof
from gyrolab.present.reports import ErrataReport


def test_every_text_erratum_has_a_proof_and_it_passes():
    ids = {e.id for e in text_errata()}
    assert ids == set(PROOFS), "every text erratum needs exactly one proof"
    for erratum_id, prove in PROOFS.items():
        evidence = prove()
        assert isinstance(evidence, str) and evidence, erratum_id
        assert proof(erratum_id) == evidence


def test_a_proof_of_an_unknown_erratum_is_refused():
    with pytest.raises(ValueError, match="no proof of a text erratum 'T-9.9'; proved: D-sheet-moon-mass"):
        proof("T-9.9")


def test_errata_ids_unique_and_fields_filled():
    ids = [e.id for e in answer_errata()] + [e.id for e in text_errata()]
    assert len(ids) == len(set(ids))
    for e in answer_errata():
        assert e.cause and e.evidence and e.hypothesis, e.id


@pytest.mark.parametrize(
    "erratum_id", [e.id for e in answer_errata() if e.hypothesis == "typo" and e.quantity == "J_o"]
)
def test_typo_errata_are_contradicted_by_the_books_own_row(erratum_id):
    """A 'typo' J_o is refuted by the book's own H_o of the same row: printed H_o / ω_o agrees with our J_o."""
    e = next(x for x in answer_errata() if x.id == erratum_id)
    task = get_task(e.task)
    assert e.quantity == "J_o"
    answers = task.printed_answers()[e.variant]
    sol = task.solve(e.variant)
    H_printed, H_unit = answers["H_o"]
    J_from_book = (
        H_printed.value * magnitude_in(sol.result("H_o"), "kg*m^2/s") / magnitude_in(sol.result("H_o"), H_unit)
    )
    J_from_book /= sol.result("omega_o").to("rad/s").magnitude
    J_printed, J_unit = answers["J_o"]
    ours = magnitude_in(sol.result("J_o"), J_unit)
    from_book = J_from_book / magnitude_in(sol.result("J_o"), "kg*m^2") * ours
    assert J_printed.format_like(from_book) == e.ours


def test_errata_report_renders_every_erratum_with_an_anchor():
    report = ErrataReport()
    html = report._repr_html_()
    for e in answer_errata():
        assert f"id='erratum-{e.id.lower().replace('.', '-').replace('_', '-')}'" in html
    assert len(report.text_rows) == len(text_errata())


def test_transposed_digits_in_2_13_variant_4():
    """2.13 v4 and 2.12 v4 have the same J_e and n; the book prints 571 Hz for 2.12 and 517 for 2.13."""
    a, b = get_task("2.12"), get_task("2.13")
    assert a.solve("4").results["f"] == b.solve("4").results["f"]
    assert a.printed_answers()["4"]["f"][0].text == "571"
    assert b.printed_answers()["4"]["f"][0].text == "517"


def test_errata_report_names_quantities_as_a_reader_does():
    """An erratum's quantity is shown by its caption (words and symbol), never by its internal name; the erratum's
    own id (A-2.12-1-theta_m) is a reference and may keep it."""
    import re

    report = ErrataReport()
    titles = re.findall(r"<b>[^<]*</b> — (.*?)</p>", report._repr_html_())  # each card's heading line
    lines = [line for line in repr(report).splitlines() if line.startswith("  Задача ")]
    shown = "\n".join(titles + lines)
    internal = {e.quantity for e in answer_errata() if not re.fullmatch(r"[A-Za-z]", e.quantity)}
    assert internal >= {"theta_m", "T_m"}
    leaked = sorted(q for q in internal if re.search(rf"(?<![\w]){re.escape(q)}(?![\w])", shown))
    assert leaked == []
    assert "амплітуда нутації (ϑ<sub>m</sub>)" in report._repr_html_() and "амплітуда нутації (ϑₘ)" in repr(report)
    assert len(lines) == len(answer_errata())  # every answer erratum, by its task, without its id
    assert not re.search(r"[ATD]-\d", "\n".join(titles + lines))  # a card's title says what it is, not its id

"""The claims of the prose about how things move (issue 27, item 1): each sentence's words are on its page, and the
full model (or the animation the reader watches) agrees with them; a planted motion that contradicts the words fails.
"""

from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest

import gyrolab.course.claims as course_claims
from gyrolab.core.claim import Claim
from gyrolab.core.invariants import InvariantError
from gyrolab.course.claims import CLAIMS as MODEL_CLAIMS
from gyrolab.present.claims import CLAIMS as ANIMATION_CLAIMS

BOOK = Path(__file__).resolve().parents[1] / "book"
CLAIMS = MODEL_CLAIMS + ANIMATION_CLAIMS
#: Sentences the reviews proved false (issue 27): they must not come back.
FORMER_FALSE = {
    "chapter2": [
        "рушає не туди, куди штовхнули, а під прямим кутом до імпульсу",
        "вісь так само йде під прямим кутом до моменту",
        "Прецесійна теорія відкидає лише швидкі нутаційні коливання",
        "зникає щоразу, коли Місяць чи Сонце перетинає площину екватора",
    ],
    "chapter4": [
        "Кути рамок — частки градуса",
        "нахил змінює знак, і все повторюється",
        "дрібні петлі з вістрями",
        "Найбільша похибка — на курсі точно на північ, бо",
    ],
}


def _prose(page: str) -> str:
    cells = nbformat.read(BOOK / f"{page}.ipynb", as_version=4).cells
    return re.sub(r"\s+", " ", " ".join(c.source for c in cells if c.cell_type == "markdown"))


def test_claims_have_unique_ids():
    assert len({c.id for c in CLAIMS}) == len(CLAIMS)


@pytest.mark.parametrize("claim", CLAIMS, ids=lambda c: c.id)
def test_a_claims_words_are_on_its_page_once(claim):
    assert _prose(claim.page).count(re.sub(r"\s+", " ", claim.words)) == 1, claim.words


@pytest.mark.parametrize("claim", CLAIMS, ids=lambda c: c.id)
def test_the_model_agrees_with_the_claim(claim):
    assert claim.verify()


@pytest.mark.parametrize("page", sorted(FORMER_FALSE))
def test_the_sentences_proved_false_are_gone(page):
    prose = _prose(page)
    assert [words for words in FORMER_FALSE[page] if words in prose] == []


def test_a_motion_against_the_words_fails_its_claim(monkeypatch):
    """Planted: a motion whose apex leaves at right angles to the push (ξ and η swapped) — what the old sentence
    said; the claim's check refuses it."""
    real_apex = course_claims._apex

    def sideways(run):
        e = real_apex(run)
        return e[[1, 0, 2]]

    monkeypatch.setattr(course_claims, "_apex", sideways)
    (claim,) = [c for c in MODEL_CLAIMS if c.id == "2-impulse-apex"]
    with pytest.raises(InvariantError, match="2-impulse-apex.*along the push"):
        claim.verify()


def test_a_check_that_returns_no_evidence_is_refused():
    with pytest.raises(InvariantError, match="no evidence"):
        Claim("empty", "chapter2", "слова", lambda: "").verify()

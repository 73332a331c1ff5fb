"""The motion player (gyrolab.present.animation) in Chromium: a standalone page with two players, served on localhost.

Like the other browser tests it runs when --built-book is given (tests/conftest.py), but it needs no built book:
the page is written here.  Screenshots go to tests/output/screenshots/.
"""

from __future__ import annotations

import pathlib
import sys
from urllib.parse import urlparse

import pytest

from gyrolab.present.animation import gyrocompass_animation, impulse_animation

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "book" / "_pdf"))
from print_book import serve  # noqa: E402  (the printer's own local server, as test_built_book uses it)

SHOTS = ROOT / "tests" / "output" / "screenshots"
FIRST, SECOND = ".gl-anim >> nth=0", ".gl-anim >> nth=1"


@pytest.fixture(scope="module")
def players():
    """The page's two players (small runs: the browser's work, not the simulation's, is under test)."""
    return impulse_animation(frames=121, playback_s=1.5), gyrocompass_animation(frames=97, playback_s=1.5)


@pytest.fixture(scope="module")
def page_url(tmp_path_factory, players):
    directory = tmp_path_factory.mktemp("animation")
    body = "".join(p._repr_html_() for p in players)
    (directory / "index.html").write_text(
        '<!doctype html><html lang="uk"><head><meta charset="utf-8"><link rel="icon" href="data:,">'
        '<meta name="viewport" content="width=device-width, initial-scale=1"><title>Анімації</title></head>'
        f'<body style="margin:8px;max-width:960px">{body}<p>кінець сторінки</p></body></html>',
        encoding="utf-8",
    )
    server = serve(directory)
    yield f"http://127.0.0.1:{server.server_address[1]}/index.html"
    server.shutdown()


def _local(url: str) -> bool:
    parsed = urlparse(url)
    return parsed.scheme in ("data", "blob", "about") or parsed.hostname in ("127.0.0.1", "localhost", "::1")


def _open(chromium, url, **context_options):
    """A page of a new context, every request off localhost aborted and recorded, every console error recorded."""
    context = chromium.new_context(locale="uk-UA", **context_options)
    page = context.new_page()
    problems = {"errors": [], "external": []}

    def route(r):
        if _local(r.request.url):
            r.continue_()
        else:
            problems["external"].append(r.request.url)
            r.abort()

    page.route("**/*", route)
    page.on("console", lambda m: problems["errors"].append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: problems["errors"].append(str(e)))
    page.goto(url, wait_until="load")
    return context, page, problems


def _state(page, which):
    player = page.locator(which)
    return {
        "frame": int(player.locator("input[type=range]").input_value()),
        "time": player.locator("output").inner_text(),
        "play": player.locator('button[data-act="play"]').get_attribute("aria-label"),
    }


def _pixels(page, which) -> str:
    return page.locator(f"{which} >> canvas.gl-anim-2d").evaluate("c => c.toDataURL()")


def _time_text(anim, frame: int) -> str:
    t = anim.times[frame]
    digits = anim.payload()["tdigits"]
    return f"t = {t:.{digits}f} с".replace(".", ",")


def test_play_pause_step_keyboard_and_two_independent_players(chromium, page_url, players):
    context, page, problems = _open(
        chromium, page_url, viewport={"width": 1100, "height": 900}, reduced_motion="reduce"
    )
    first = page.locator(FIRST)
    # reduced motion: nothing plays by itself
    page.wait_for_timeout(300)
    assert _state(page, FIRST) == {"frame": 0, "time": "t = 0,0000 с", "play": "Відтворити"}
    assert page.locator(".gl-anim-nojs").count() == 0  # the script ran in both players: the no-JavaScript note is gone

    # play: the frames advance and the canvas changes; pause: they stop
    before = _pixels(page, FIRST)
    first.get_by_role("button", name="Відтворити").click()
    page.wait_for_timeout(400)
    assert _state(page, FIRST)["play"] == "Пауза"
    first.get_by_role("button", name="Пауза").click()
    paused = _state(page, FIRST)
    assert 0 < paused["frame"] < 120 and paused["time"] != "t = 0,0000 с" and _pixels(page, FIRST) != before
    page.wait_for_timeout(300)
    assert _state(page, FIRST) == paused

    # a step is exactly one frame, and the readout is that frame's time with a decimal comma
    first.get_by_role("button", name="На початок").click()
    first.get_by_role("button", name="Крок уперед").click()
    assert _state(page, FIRST)["frame"] == 1 and _state(page, FIRST)["time"] == _time_text(players[0], 1)
    first.get_by_role("button", name="Крок уперед").click()
    first.get_by_role("button", name="Крок назад").click()
    assert _state(page, FIRST)["frame"] == 1

    # the scrubber
    first.locator("input[type=range]").fill("60")
    assert _state(page, FIRST) == {"frame": 60, "time": _time_text(players[0], 60), "play": "Відтворити"}

    # the keyboard: the picture takes focus; arrows step, Home restarts, the space bar plays and pauses
    first.locator("canvas.gl-anim-3d").focus()
    page.keyboard.press("ArrowRight")
    assert _state(page, FIRST)["frame"] == 61
    page.keyboard.press("ArrowLeft")
    page.keyboard.press("ArrowLeft")
    assert _state(page, FIRST)["frame"] == 59
    page.keyboard.press("Home")
    assert _state(page, FIRST)["frame"] == 0
    page.keyboard.press("Space")
    page.wait_for_timeout(300)
    assert _state(page, FIRST)["play"] == "Пауза"
    page.keyboard.press("Space")
    stopped = _state(page, FIRST)
    assert stopped["play"] == "Відтворити" and stopped["frame"] > 0
    # Tab reaches the buttons, and Enter presses one
    first.get_by_role("button", name="На початок").focus()
    page.keyboard.press("Tab")
    assert page.evaluate("document.activeElement.getAttribute('aria-label')") == "Крок назад"
    page.keyboard.press("Tab")
    page.keyboard.press("Tab")
    page.keyboard.press("Enter")  # «Крок уперед»
    assert _state(page, FIRST)["frame"] == stopped["frame"] + 1

    # played to the end, the run stops on its last frame; the second player never moved
    first.get_by_role("button", name="Відтворити").click()
    page.wait_for_timeout(2200)
    assert _state(page, FIRST) == {"frame": 120, "time": _time_text(players[0], 120), "play": "Відтворити"}
    assert _state(page, SECOND) == {"frame": 0, "time": "t = 0 с (0,0 хв)", "play": "Відтворити"}

    # and the second player on its own: a step there leaves the first where it is
    page.locator(SECOND).get_by_role("button", name="Крок уперед").click()
    assert _state(page, SECOND)["frame"] == 1 and _state(page, FIRST)["frame"] == 120
    assert "відхилення за азимутом збільшено" in page.locator(SECOND).inner_text()

    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / "animation_desktop.png"), full_page=True)
    assert problems == {"errors": [], "external": []}
    context.close()


def test_it_plays_by_itself_only_without_reduced_motion(chromium, page_url):
    context, page, problems = _open(
        chromium, page_url, viewport={"width": 1100, "height": 900}, reduced_motion="no-preference"
    )
    page.wait_for_timeout(500)
    assert _state(page, FIRST)["frame"] > 0  # in view: it started
    assert problems == {"errors": [], "external": []}
    context.close()


def test_nothing_overflows_a_phone(chromium, page_url):
    context, page, problems = _open(
        chromium,
        page_url,
        viewport={"width": 390, "height": 844},
        is_mobile=True,
        has_touch=True,
        reduced_motion="reduce",
    )
    page.wait_for_timeout(200)
    wide = page.evaluate("""() => {
        const vw = document.documentElement.clientWidth, out = [];
        if (document.documentElement.scrollWidth > vw)
            out.push('page scrolls sideways: ' + document.documentElement.scrollWidth);
        for (const e of document.querySelectorAll('.gl-anim, .gl-anim *')) {
            const r = e.getBoundingClientRect();
            if (r.width && r.right > vw + 0.5)
                out.push(e.tagName + '.' + e.className + ' ends at ' + Math.round(r.right));
        }
        return out;
    }""")
    assert wide == []
    # the two views are stacked, each as wide as the player
    boxes = page.locator(f"{FIRST} >> canvas").evaluate_all("cs => cs.map(c => c.getBoundingClientRect().toJSON())")
    assert boxes[1]["top"] >= boxes[0]["bottom"] and boxes[0]["width"] > 300
    page.locator(FIRST).get_by_role("button", name="Крок уперед").tap()
    assert _state(page, FIRST)["frame"] == 1
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / "animation_phone.png"), full_page=True)
    assert problems == {"errors": [], "external": []}
    context.close()


@pytest.mark.parametrize("page_name, count", [("chapter2", 2), ("chapter4", 3), ("chapter5", 2)])
def test_the_books_players_start_from_the_pages_one_shared_script(chromium, book_url, page_name, count):
    """In the built book a player carries no code of its own: the page's _static/gyrolab-player.js starts each one
    (the no-JavaScript note goes, the time is shown, a step moves only that player)."""
    context, page, problems = _open(chromium, f"{book_url}/book/{page_name}.html", reduced_motion="reduce")
    try:
        assert page.locator(".gl-anim").count() == count
        page.wait_for_function("() => document.querySelectorAll('.gl-anim-nojs').length === 0")
        last = page.locator(".gl-anim").last
        last.scroll_into_view_if_needed()
        before = [page.locator(".gl-anim").nth(k).locator("input[type=range]").input_value() for k in range(count)]
        last.locator('button[data-act="forward"]').click()
        after = [page.locator(".gl-anim").nth(k).locator("input[type=range]").input_value() for k in range(count)]
        assert after[:-1] == before[:-1] and int(after[-1]) == int(before[-1]) + 1, (before, after)
        assert problems == {"errors": [], "external": []}
    finally:
        context.close()

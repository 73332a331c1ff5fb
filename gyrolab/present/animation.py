"""Animations of the simulated motion: the body in 3D and the apex trace growing, played in the page.

A :class:`MotionAnimation` is a trajectory of :func:`gyrolab.mechanics.seam.simulate` — computed when the cell
runs, from the same compiled models the tests check — turned into a small self-contained player: one
``text/html`` output with an inline script (vanilla JavaScript, ``animation_player.js`` of this package, no CDN,
no file beside it) that draws on two canvases.  The built book (myst-nb writes the HTML as it is) and JupyterLab
(a trusted output's script runs when the cell is executed) show the same thing.  Several players on one page do
not share anything: each script finds its own container (``document.currentScript``) and keeps its state in a
closure.

What the player receives, per frame, is two angles of the main axis (the apex trace), quantized to 16-bit
integers over their range and written as base64: a few kilobytes for hundreds of frames.  The 3D picture is
rebuilt from them in the browser; the small angles of a gyroscope are magnified for it by a factor that the
player states (``відхилення збільшено в 10⁴ разів``), while the trace beside it is drawn in true angles.

* :func:`animate` — any trajectory with a :class:`Scene` and its two apex angles;
  :func:`apex_angles` — those angles for a rotor's main axis (outputs ``e_xi``, ``e_eta``, ``e_zeta``);
* :func:`impulse_animation`, :func:`step_moment_animation` — the balanced gyroscope after an impulse (the
  nutation cone) and under a suddenly applied moment (precession and nutation, the cycloid);
  :func:`gyropendulum_animation` — the slow precession and the fast nutation of a gyropendulum;
  :func:`gimbal_animation` — the gimbal gyroscope's nutation and drift; :func:`gyrocompass_animation` — the
  pendulous gyrocompass swinging about the meridian.

Examples
--------
>>> anim = impulse_animation(frames=61)
>>> anim.frames, anim.scale
(61, (5.0, 5.0))
>>> print(anim.scale_note())
відхилення збільшено в 5 разів
>>> "text/html" in anim._repr_mimebundle_() and "http" not in anim._repr_html_()
True
>>> impulse_animation(frames=1)
Traceback (most recent call last):
...
ValueError: frames = 1: an animation needs 2 to 2000 frames
"""

from __future__ import annotations

import base64
import json
import math
import re
from dataclasses import dataclass, field
from functools import lru_cache
from importlib.resources import files

import numpy as np

from gyrolab.core.notation.locale import DECIMAL, MINUS
from gyrolab.core.notation.numbers import reader_number
from gyrolab.core.notation.symbols import symbol
from gyrolab.core.notation.tex import superscript
from gyrolab.core.notation.words import agreeing, counted
from gyrolab.core.units import Q_
from gyrolab.course.experiments import gimbal_formulas
from gyrolab.mechanics.models import balanced_gyroscope, gimbal_model, gyropendulum, pendulous_gyrocompass
from gyrolab.mechanics.seam import Trajectory, equilibrium, linear_modes, simulate
from gyrolab.present.base import HtmlView
from gyrolab.present.html import escape

__all__ = [
    "PAYLOAD_BUDGET",
    "quantize",
    "impulse_animation",
    "step_moment_animation",
    "gyropendulum_animation",
    "gimbal_animation",
    "gyrocompass_animation",
    "player_call",
    "shared_player",
]

#: What the player can draw: a rotor on its main axis, the gimbal gyroscope's rings, a compass over the horizon.
KINDS = ("rotor", "gimbal", "compass")
#: Frames an animation may have: a few hundred are smooth; the payload grows by 4 bytes (≈5.3 in base64) a frame.
MAX_FRAMES = 2000
#: Bytes of HTML one animation may add to a page (a chapter page should stay within about 2 MB).
PAYLOAD_BUDGET = 150_000
#: The largest magnified deviation the 3D picture aims at, rad (about 34°): clearly visible, far from 90°.
TARGET_DEVIATION = 0.6
#: Angle units of the trace: (units per radian, label), the largest that keeps the trace's extent ≥ 2 units.
_ANGLE_UNITS = ((180 / math.pi, "°"), (180 / math.pi * 60, "′"), (180 / math.pi * 3600, "″"))
_INT16_LEVELS = 65535


@lru_cache(maxsize=1)
def _read_player() -> str:
    """animation_player.js as it goes into a page: without its indentation, blank lines and whole-line comments."""
    source = files("gyrolab.present").joinpath("animation_player.js").read_text(encoding="utf-8")
    lines = (line.strip() for line in source.splitlines())
    return "\n".join(line for line in lines if line and not line.startswith("//"))


def player_call() -> str:
    """The script that starts a player from inside it (the player is its parent element): the player's code inline,
    so that a notebook's output plays by itself, in JupyterLab as in a saved page."""
    return f"<script>({_read_player().strip()})(document.currentScript.parentElement);</script>"


def shared_player() -> str:
    """The same code as one script for a whole page, which starts every player on it: the built book loads it once
    a page (book/_ext/gyrolab_sphinx.py) instead of a copy inside each player (19 KB each)."""
    return f'document.querySelectorAll("div.gl-anim").forEach(({_read_player().strip()}));\n'


# --- checks of the arguments ----------------------------------------------------------------------------------
def _positive(name: str, value, what: str = "a positive number") -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} = {value!r}: expected {what}")
    x = float(value)
    if not math.isfinite(x) or x <= 0:
        raise ValueError(f"{name} = {value!r}: expected {what}")
    return x


def _finite(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} = {value!r}: expected a finite number")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{name} = {value!r}: expected a finite number")
    return x


def _frames(frames) -> int:
    if isinstance(frames, bool) or not isinstance(frames, (int, np.integer)):
        raise TypeError(f"frames = {frames!r}: expected a whole number from 2 to {MAX_FRAMES}")
    if not 2 <= frames <= MAX_FRAMES:
        raise ValueError(f"frames = {frames}: an animation needs 2 to {MAX_FRAMES} frames")
    return int(frames)


def _unit_vector(name: str, v) -> tuple:
    a = np.asarray(v, dtype=float)
    if a.shape != (3,) or not np.all(np.isfinite(a)) or abs(np.linalg.norm(a) - 1.0) > 1e-9:
        raise ValueError(f"{name} = {v!r}: expected a unit vector of three finite numbers")
    return tuple(float(x) for x in a)


# --- Ukrainian text -------------------------------------------------------------------------------------------
def _number(x: float, digits: int = 3) -> str:
    """``x`` with ``digits`` significant digits as a Ukrainian reader writes it: ``5·10⁻⁴``, ``0,01``, ``20 000``.

    >>> _number(5e-4), _number(0.01), _number(20000.0), _number(9672.4)  # thousands grouped by a no-break space
    ('5·10⁻⁴', '0,01', '20\xa0000', '9670')
    """
    if x != 0 and not 1e-3 <= abs(x) < 1e5:
        mantissa, power = f"{x:.{digits - 1}e}".split("e")
        mantissa = mantissa.rstrip("0").rstrip(".") if "." in mantissa else mantissa
        return reader_number(f"{mantissa}e{int(power)}")
    return reader_number(np.format_float_positional(x, precision=digits, unique=True, fractional=False, trim="-"))


def _times(k: float) -> str:
    """«5 разів», «2 рази», «4,7 раза», «10⁴ разів», «2·10³ разів»: how many times, for «збільшено в …».

    >>> [_times(k) for k in (5, 2, 4.7, 21, 1e4, 2e3)]
    ['5 разів', '2 рази', '4,7 раза', '21 раз', '10⁴ разів', '2·10³ разів']
    """
    if k >= 1000:
        power = int(math.floor(math.log10(k) + 1e-9))
        mantissa = round(k / 10**power, 2)
        head = "" if mantissa == 1 else f"{reader_number(f'{mantissa:g}')}·"
        return f"{head}10{superscript(power)} {agreeing(10**power, 'раз')}"  # a whole number ending in 0: «разів»
    return counted(reader_number(f"{float(f'{k:.2g}'):g}"), "раз")


def nice_scale(deviation: float, target: float = TARGET_DEVIATION) -> float:
    """The magnification 1, 2, 5 × 10ⁿ nearest (in ratio) to ``target / deviation`` that keeps ``deviation·k`` ≤ 1 rad;
    never < 1.

    >>> nice_scale(0.127), nice_scale(2e-5), nice_scale(0.9)
    (5.0, 20000.0, 1.0)
    """
    deviation = _positive("deviation", deviation, "a positive angle, rad")
    wanted = target / deviation
    if wanted <= 1:
        return 1.0
    power = math.floor(math.log10(wanted))
    candidates = [m * 10.0**p for p in (power - 1, power, power + 1) for m in (1, 2, 5)]
    best = min(candidates, key=lambda k: abs(math.log(k / wanted)))
    while best > 1 and best * deviation > 1.0:
        best = max(c for c in candidates + [1.0] if c < best)
    return float(max(best, 1.0))


def _angle_unit(extent: float) -> tuple:
    """(units per radian, label) of the largest of °, ′, ″ in which ``extent`` (rad) is at least 2 units."""
    return next(((f, u) for f, u in _ANGLE_UNITS if extent * f >= 2), _ANGLE_UNITS[-1])


# --- quantization ---------------------------------------------------------------------------------------------
def quantize(values) -> dict:
    """Finite ``values`` as little-endian 16-bit integers over their range, base64: {"lo", "hi", "b64"}.

    A value comes back (:func:`dequantize`) within half a step, step = (hi − lo)/65535.

    >>> channel = quantize([0.0, 0.25, 1.0])
    >>> channel["lo"], channel["hi"], dequantize(channel).round(4).tolist()
    (0.0, 1.0, [0.0, 0.25, 1.0])
    """
    v = np.asarray(values, dtype=float)
    if v.ndim != 1 or v.size == 0 or not np.all(np.isfinite(v)):
        raise ValueError(f"quantize needs a non-empty row of finite numbers, got shape {v.shape}")
    lo, hi = _outward(float(v.min()), float(v.max()))
    span = hi - lo
    levels = np.zeros(v.size) if span == 0 else np.rint((v - lo) / span * _INT16_LEVELS)
    q = (levels - 32768).astype("<i2")
    return {"lo": lo, "hi": hi, "b64": base64.b64encode(q.tobytes()).decode("ascii")}


def _outward(lo: float, hi: float, digits: int = 6) -> tuple[float, float]:
    """``lo`` rounded down and ``hi`` up to ``digits`` significant digits of the larger magnitude.

    The stored player (a notebook output nbval compares exactly) then holds no integrator noise in its range; the
    quantization step grows by at most a part in 10⁵.

    >>> _outward(-0.01745329249039916, 0.12715108110388765)
    (-0.017454, 0.127152)
    """
    size = max(abs(lo), abs(hi))
    if size == 0:
        return 0.0, 0.0
    step = 10.0 ** (math.floor(math.log10(size)) - digits + 1)
    down, up = (
        float(f"{math.floor(lo / step) * step:.{digits + 2}g}"),
        float(f"{math.ceil(hi / step) * step:.{digits + 2}g}"),
    )
    return min(down, lo), max(up, hi)


def _tidy(value, digits: int = 9):
    """Every float in ``value`` (nested lists and dicts) to ``digits`` significant digits,
    for a stable stored output."""
    if isinstance(value, float):
        return float(f"{value:.{digits}g}")
    if isinstance(value, dict):
        return {k: _tidy(v, digits) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_tidy(v, digits) for v in value]
    return value


def dequantize(channel: dict) -> np.ndarray:
    """The values of a :func:`quantize` channel, as the player decodes them."""
    q = np.frombuffer(base64.b64decode(channel["b64"]), dtype="<i2").astype(float)
    return channel["lo"] + (q + 32768) * (channel["hi"] - channel["lo"]) / _INT16_LEVELS


# --- the scene and the animation ------------------------------------------------------------------------------
@dataclass(frozen=True)
class Scene:
    """What the player draws and how it reads the two angles of each frame.

    Parameters
    ----------
    kind : {"rotor", "gimbal", "compass"}
        ``rotor``: a disc on the main axis; the angles (x, y) are the apex's deviations from ``e0`` towards ``u``
        and ``v`` (:func:`apex_angles`), the axis drawn is e0 + tan(kx)·u + tan(ky)·v.  ``gimbal``: x = α of the
        outer gimbal, y = β − ``beta0`` of the inner one (rotations about ξ, then about the inner axis).
        ``compass``: x = the azimuth α of the main axis (east of north), y = its elevation β.
    title, subtitle : Ukrainian text above the player (the instrument; its parameters).
    x_label, y_label : Ukrainian names of the trace's axes (the unit is added).
    world : 3×3 rows: the picture's right, depth and up directions in the model's fixed axes.
    axes : ((unit vector, label), …) fixed axes drawn in the picture.
    arrows : ((unit vector, label), …) moments or impulses drawn from the support.
    e0, u, v : unit vectors (rotor): the main axis at the start and the directions of the two deviations.
    centre : distance of the disc from the support along the axis (0: balanced; > 0: a pendulum's body).
    beta0 : the inner gimbal's angle at the start, rad (gimbal).
    marker : (x, y) in rad marked on the trace (an equilibrium), or None.
    marker_label : Ukrainian label of the marker.
    equal_aspect : the trace's axes to the same scale (the apex's true shape).
    """

    kind: str
    title: str
    x_label: str
    y_label: str
    subtitle: str = ""
    world: tuple = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    axes: tuple = ()
    arrows: tuple = ()
    e0: tuple = (0.0, 0.0, 1.0)
    u: tuple = (1.0, 0.0, 0.0)
    v: tuple = (0.0, 1.0, 0.0)
    centre: float = 0.0
    beta0: float = 0.0
    marker: tuple | None = None
    marker_label: str = ""
    equal_aspect: bool = True

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"kind = {self.kind!r}: the player draws {', '.join(KINDS)}")
        for name in ("e0", "u", "v"):
            _unit_vector(name, getattr(self, name))
        world = np.asarray(self.world, dtype=float)
        if world.shape != (3, 3) or not np.allclose(world @ world.T, np.eye(3), atol=1e-9) or np.linalg.det(world) < 0:
            raise ValueError(f"world = {self.world!r}: expected a rotation (three orthonormal rows, right-handed)")
        if self.kind == "rotor" and (
            abs(np.dot(self.e0, self.u)) > 1e-9
            or abs(np.dot(self.e0, self.v)) > 1e-9
            or abs(np.dot(self.u, self.v)) > 1e-9
        ):
            raise ValueError(
                f"e0 = {self.e0}, u = {self.u}, v = {self.v}: a rotor's three directions must be perpendicular"
            )


def apex_angles(trajectory: Trajectory, e0, u, v) -> tuple:
    """The main axis e(t) as two angles (rad): towards ``u`` and ``v`` from ``e0``, atan2(e·u, e·e0) and atan2(e·v,
    e·e0).

    ``e`` is the model's output ``e_xi``, ``e_eta``, ``e_zeta``.  For small deviations they are the projections of the
    apex on ``u`` and ``v``; e0 + tan x·u + tan y·v points along e exactly (while e·e0 > 0).
    """
    e = np.vstack([trajectory["e_xi"], trajectory["e_eta"], trajectory["e_zeta"]])
    along = np.asarray(e0, dtype=float) @ e
    if np.any(along <= 0):
        raise ValueError(
            "the main axis turns 90° or more away from e0: the apex angles are not defined (choose another e0)"
        )
    return np.arctan2(np.asarray(u, dtype=float) @ e, along), np.arctan2(np.asarray(v, dtype=float) @ e, along)


@dataclass(repr=False)  # the view's repr is its plain text (gyrolab.present.base)
class MotionAnimation(HtmlView):
    """A simulated motion as a player: ``_repr_html_`` / ``_repr_mimebundle_`` for the notebook and the built book.

    Attributes
    ----------
    trajectory : the :class:`~gyrolab.mechanics.seam.Trajectory` the frames come from (one frame a sample).
    scene : :class:`Scene`
    x, y : the two angles of each frame, rad (see :class:`Scene`).
    scale : (kx, ky) the magnification of the 3D picture's deviations.
    playback_s : seconds the whole run takes to play.
    autoplay : play once when the player comes into view (never when the reader asks for reduced motion).
    """

    trajectory: Trajectory
    scene: Scene
    x: np.ndarray
    y: np.ndarray
    scale: tuple
    playback_s: float
    autoplay: bool = True
    _page: str | None = field(default=None, repr=False, compare=False)

    @property
    def frames(self) -> int:
        return len(self.trajectory.t)

    @property
    def times(self) -> np.ndarray:
        return self.trajectory.t

    def scale_note(self) -> str:
        """What the 3D picture magnifies, in Ukrainian."""
        kx, ky = self.scale
        if kx == ky:
            return "кути показано без збільшення" if kx == 1 else f"відхилення збільшено в {_times(kx)}"
        part = lambda k: "без збільшення" if k == 1 else f"в {_times(k)}"  # noqa: E731
        return f"на рисунку відхилення за азимутом збільшено {part(kx)}, нахил — {part(ky)}"

    def speed_note(self) -> str:
        """How much slower or faster than the real motion the run plays, in Ukrainian."""
        real = float(self.times[-1] - self.times[0])
        ratio = real / self.playback_s
        if 0.95 <= ratio <= 1.05:
            return "рух показано в справжньому темпі"
        word, k = ("прискорено", ratio) if ratio > 1 else ("сповільнено", 1 / ratio)
        return f"рух {word} в {_times(float(f'{k:.2g}'))}"

    def payload(self) -> dict:
        """The data the player reads (JSON): the frames' angles quantized, the scene, the Ukrainian labels."""
        t = self.times
        dt = float((t[-1] - t[0]) / (len(t) - 1))
        s = self.scene
        x_extent, y_extent = (float(np.max(np.abs(a))) or 1.0 for a in (self.x, self.y))
        if s.equal_aspect:
            x_extent = y_extent = max(x_extent, y_extent)
        x_unit, y_unit = _angle_unit(x_extent), _angle_unit(y_extent)
        t_end = float(t[-1])
        payload = {
            "kind": s.kind,
            "title": s.title,
            "subtitle": s.subtitle,
            "n": len(t),
            "t0": float(t[0]),
            "dt": dt,
            "tdigits": max(0, min(6, math.ceil(-math.log10(dt) - 1e-9))),
            "minutes": t_end >= 600,
            "x": quantize(self.x),
            "y": quantize(self.y),
            "k": [float(self.scale[0]), float(self.scale[1])],
            "xunit": [x_unit[0], x_unit[1]],
            "yunit": [y_unit[0], y_unit[1]],
            "xlabel": s.x_label,
            "ylabel": s.y_label,
            "equal": s.equal_aspect,
            "world": [list(r) for r in s.world],
            "axes": [[list(v), label] for v, label in s.axes],
            "arrows": [[list(v), label] for v, label in s.arrows],
            "e0": list(s.e0),
            "u": list(s.u),
            "v": list(s.v),
            "centre": s.centre,
            "beta0": s.beta0,
            "marker": None if s.marker is None else [float(s.marker[0]), float(s.marker[1])],
            "markerLabel": s.marker_label,
            "playMs": round(self.playback_s * 1000),
            "autoplay": bool(self.autoplay),
            "notes": [self.scale_note(), self.speed_note()],
            "decimal": DECIMAL,
            "minus": MINUS,
        }
        return _tidy(payload)

    def title(self) -> str:
        return self.scene.title

    def _html(self) -> str:
        if self._page is None:
            self._page = _player_html(self.payload())
        return self._page

    def _text(self) -> str:
        t = self.times
        return (
            f"Анімація «{self.scene.title}»: {counted(self.frames, 'кадр')}, t від {_number(float(t[0]))} до "
            f"{_number(float(t[-1]))} с; {self.scale_note()}. Її показують JupyterLab (запустіть клітинку) і "
            "вебверсія зошита."
        )

    def _repr_mimebundle_(self, include=None, exclude=None) -> dict:
        return {"text/html": self._repr_html_(), "text/plain": repr(self)}

    @property
    def html_bytes(self) -> int:
        """Bytes (UTF-8) that the player adds to a page."""
        return len(self._repr_html_().encode("utf-8"))


_STYLE = (
    ".gl-anim{font:14px/1.35 system-ui,-apple-system,'Segoe UI',sans-serif;color:#222;background:#fff;border:1px "
    "solid #ccc;border-radius:6px;padding:8px;margin:8px "
    "0;max-width:100%;box-sizing:border-box;overflow:hidden}.gl-anim *{box-sizing:border-box}.gl-anim "
    ".gl-anim-title{font-weight:600;margin:0 0 2px}.gl-anim .gl-anim-sub{color:#555;font-size:12px;margin:0 0 "
    "6px}.gl-anim .gl-anim-views{display:flex;flex-wrap:wrap;gap:8px}.gl-anim "
    "canvas{display:block;max-width:100%;border:1px solid "
    # a drag across the 3D picture turns it, a vertical swipe scrolls the page; the 2D trace leaves every touch to it
    "#e2e2e2;border-radius:4px;background:#fff}.gl-anim canvas.gl-anim-3d{touch-action:pan-y}"
    ".gl-anim canvas:focus-visible,.gl-anim button:focus-visible,.gl-anim "
    "input:focus-visible{outline:3px solid #1a5fb4;outline-offset:2px}.gl-anim "
    ".gl-anim-controls{display:flex;flex-wrap:wrap;align-items:center;gap:6px;margin-top:8px}.gl-anim "
    "button{font:inherit;min-width:44px;min-height:44px;padding:2px 10px;border:1px solid "
    "#888;border-radius:4px;background:#f4f4f4;color:#111;cursor:pointer}.gl-anim "
    "button:hover{background:#e6e6e6}.gl-anim input[type=range]{flex:1 1 "
    "140px;min-width:120px;max-width:100%;margin:0}.gl-anim "
    "output{font-variant-numeric:tabular-nums;min-width:9.5em;white-space:nowrap}.gl-anim "
    ".gl-anim-note{font-size:12px;color:#444;margin:6px 0 0}"
    # what the reader can do says only what the medium allows: keys where there is a keyboard and a mouse,
    # nothing that moves on paper (a frame is printed, and a note says so)
    # (the paper's note is also hidden="hidden": a notebook not yet trusted shows the player without this style)
    "@media (hover:none),(pointer:coarse){.gl-anim .gl-anim-keys{display:none}}"
    "@media print{.gl-anim .gl-anim-controls,.gl-anim .gl-anim-keys,.gl-anim .gl-anim-live{display:none}"
    ".gl-anim .gl-anim-paper[hidden]{display:block!important}}"
)


_PLAY, _PAUSE = "M5 3v14l12-7z", "M4 3h4v14H4zM12 3h4v14h-4z"


def _icon(path: str) -> str:
    """A button's glyph as inline SVG (a font may lack ⏮ and the like); the button's aria-label names it."""
    return (
        '<svg width="18" height="18" viewBox="0 0 20 20" aria-hidden="true" focusable="false"><path '
        f'fill="currentColor" d="{path}"/></svg>'
    )


#: What would end or change the player's ``<script type="application/json">`` element if it stood in the data: ``</``
#: (``</script>``), and ``<!--`` and ``<script``, which put the HTML parser into its «script data escaped» states.
_SCRIPT_UNSAFE = re.compile(r"</|<!--|<script", re.IGNORECASE)


def _script_safe(data_json: str) -> str:
    """JSON text that an HTML ``<script>`` element holds as it is: ``</`` written ``<\\/`` and the ``<`` of ``<!--`` and
    ``<script`` as ``\\u003c`` (both are the same string to ``JSON.parse``).

    >>> _script_safe('{"title":"</script><!-- <SCRIPT>"}')
    '{"title":"<\\\\/script>\\\\u003c!-- \\\\u003cSCRIPT>"}'
    """
    return _SCRIPT_UNSAFE.sub(lambda m: "<\\/" if m.group(0) == "</" else "\\u003c" + m.group(0)[1:], data_json)


def _player_html(data: dict) -> str:
    """The player: container, canvases, controls, the data and the script (no id: several on a page are independent)."""
    notes = "; ".join(data["notes"])
    data_json = _script_safe(json.dumps(data, ensure_ascii=False, separators=(",", ":")))
    return (
        f'<div class="gl-anim" lang="uk" role="region" aria-label="Анімація: {escape(data["title"])}">'
        f"<style>{_STYLE}</style>"
        f'<p class="gl-anim-title">{escape(data["title"])}</p>'
        f'<p class="gl-anim-sub">{escape(data["subtitle"])}</p>'
        '<div class="gl-anim-views">'
        '<canvas class="gl-anim-3d" width="320" height="280" tabindex="0" role="img" '
        f'aria-label="Тривимірний рисунок руху; {escape(data["notes"][0])}; перетягніть, щоб повернути"></canvas>'
        '<canvas class="gl-anim-2d" width="320" height="280" role="img" '
        'aria-label="Слід вершини головної осі у справжніх кутах"></canvas></div>'
        '<div class="gl-anim-controls" role="group" aria-label="Керування анімацією">'
        '<button type="button" data-act="restart" aria-label="На початок" title="На початок '
        f'(Home)">{_icon("M4 3h2v14H4zM17 3v14L7 10z")}</button>'
        '<button type="button" data-act="back" aria-label="Крок назад" title="Крок назад '
        f'(←)">{_icon("M14 3h2v14h-2zM13 3v14L4 10z")}</button>'
        '<button type="button" data-act="play" aria-label="Відтворити" title="Відтворити або зупинити '
        f'(пробіл)">{_icon(_PLAY)}</button>'
        '<button type="button" data-act="forward" aria-label="Крок уперед" title="Крок уперед '
        f'(→)">{_icon("M4 3h2v14H4zM7 3v14l9-7z")}</button>'
        f'<template class="gl-anim-pause">{_icon(_PAUSE)}</template>'
        f'<input type="range" min="0" max="{data["n"] - 1}" step="1" value="0" aria-label="Час моделювання">'
        '<output aria-live="off">t = 0 с</output></div>'
        f'<p class="gl-anim-note">{escape(notes)}. Синя лінія — пройдений слід вершини, сіра штрихова — увесь шлях.</p>'
        '<p class="gl-anim-note gl-anim-live">Кнопки зупиняють рух або ведуть його кадр за кадром; тривимірний рисунок '
        "можна повертати, перетягуючи його.</p>"
        '<p class="gl-anim-note gl-anim-keys">Клавіші: пробіл — відтворити або зупинити, ← → — крок, Home — '
        "на початок.</p>"
        '<p class="gl-anim-note gl-anim-paper" hidden="hidden">На папері — один кадр; рух показують '
        "вебверсія зошита і JupyterLab.</p>"
        '<p class="gl-anim-note gl-anim-nojs">Анімація потребує JavaScript: запустіть клітинку в JupyterLab '
        "або відкрийте вебверсію зошита.</p>"
        f'<script type="application/json" class="gl-anim-data">{data_json}</script>'
        f"{player_call()}</div>"
    )


def animate(
    trajectory: Trajectory, scene: Scene, x, y, *, scale=None, playback_s: float = 12.0, autoplay: bool = True
) -> MotionAnimation:
    """A player of ``trajectory``: one frame a sample (a uniform time grid), the angles ``x``,
    ``y`` (rad) of each frame.

    ``scale`` — the 3D picture's magnification, one number or (kx, ky); by default :func:`nice_scale` of the largest
    deviation (one factor for both angles of a rotor or a gimbal, one each for the compass's azimuth and tilt).
    """
    if not isinstance(trajectory, Trajectory):
        raise TypeError(
            f"trajectory: expected a gyrolab.mechanics.seam.Trajectory (from simulate), got {type(trajectory).__name__}"
        )
    if not isinstance(scene, Scene):
        raise TypeError(f"scene: expected a Scene, got {type(scene).__name__}")
    t = np.asarray(trajectory.t, dtype=float)
    _frames(len(t))
    steps = np.diff(t)
    if not np.all(steps > 0) or np.ptp(steps) > 1e-9 * (t[-1] - t[0]):
        raise ValueError(
            "the trajectory's times must be a uniform grid (simulate with n_points, without t_eval): the "
            "player plays frames at equal steps"
        )
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if x.shape != t.shape or y.shape != t.shape:
        raise ValueError(f"x and y need one angle a frame ({len(t)}), got shapes {x.shape} and {y.shape}")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("the angles x, y must be finite")
    playback_s = _positive("playback_s", playback_s, "a positive number of seconds")
    if not isinstance(autoplay, bool):
        raise TypeError(f"autoplay = {autoplay!r}: expected True or False")
    ref_y = y - (y[0] if scene.kind == "gimbal" else 0.0)
    if scale is None:
        if scene.kind == "compass":
            kx, ky = nice_scale(float(np.max(np.abs(x))) or 1.0), nice_scale(float(np.max(np.abs(ref_y))) or 1.0)
        else:
            k = nice_scale(max(float(np.max(np.abs(x))), float(np.max(np.abs(ref_y)))) or 1.0)
            kx = ky = k
    else:
        pair = (scale, scale) if np.ndim(scale) == 0 else tuple(scale)
        if len(pair) != 2:
            raise ValueError(f"scale = {scale!r}: expected one magnification or two (kx, ky)")
        kx, ky = (_positive("scale", k, "a positive magnification (1 = true angles)") for k in pair)
    if scene.kind == "rotor" and max(kx * float(np.max(np.abs(x))), ky * float(np.max(np.abs(y)))) >= math.pi / 2:
        raise ValueError(f"scale = {(kx, ky)}: the magnified deviation would reach 90°; choose a smaller magnification")
    return MotionAnimation(trajectory, scene, x, y, (float(kx), float(ky)), playback_s, autoplay)


# --- the instruments ------------------------------------------------------------------------------------------
def _rad_per_s(rpm: float) -> float:
    return float(Q_(rpm, "rpm").to("rad/s").magnitude)


_FIXED_AXES = (((1.0, 0.0, 0.0), "ξ"), ((0.0, 1.0, 0.0), "η"), ((0.0, 0.0, 1.0), "ζ"))
_ROTOR_TEXT = "J = {J} кг·м², Jₑ = {J_e} кг·м², n = {n} об/хв"


def impulse_animation(
    J: float = 5e-4,
    J_e: float = 3e-4,
    spin_rpm: float = 3000.0,
    impulse: float = 0.01,
    *,
    periods: float = 3.0,
    frames: int = 361,
    playback_s: float = 12.0,
    autoplay: bool = True,
) -> MotionAnimation:
    """(a) The free balanced gyroscope after an instantaneous impulse ``impulse`` (N·m·s) about the inner axis η.

    The rotor of task 2.12, variant 1 (J, J_e, kg·m²) at the slider's defaults of figure 2.8 (3000 rpm, 0.01 N·m·s);
    β̇(0) = S/J_e, as :func:`gyrolab.course.experiments.impulse_nutation` kicks it.  The apex leaves along the
    push (+ξ = S × e₀) and circles the new angular momentum, tilted from the start toward the angular impulse S (+η)
    by arctg(S/H): the nutation cone, ``periods`` periods 2π·J_e/H (claim 2-impulse-apex, gyrolab.course.claims).
    """
    J, J_e, impulse, periods = (
        _positive(n, v) for n, v in (("J", J), ("J_e", J_e), ("impulse", impulse), ("periods", periods))
    )
    spin = _rad_per_s(_positive("spin_rpm", spin_rpm, "a positive rotor speed, rev/min"))
    frames = _frames(frames)
    model = balanced_gyroscope().bind(J=J, J_e=J_e)
    t_end = periods * 2 * math.pi * J_e / (J * spin)
    run = simulate(model, model.initial_state(beta_dot=impulse / J_e, gamma_dot=spin), (0.0, t_end), n_points=frames)
    e0, u, v = (0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)
    scene = Scene(
        "rotor",
        "Вільний зрівноважений гіроскоп після удару: конус нутації",
        "відхилення до ξ",
        "відхилення до η",
        subtitle=_ROTOR_TEXT.format(J=_number(J), J_e=_number(J_e), n=_number(spin_rpm, 4))
        + f", удар S = {_number(impulse)} Н·м·с навколо η",
        axes=_FIXED_AXES,
        arrows=(((0.0, 1.0, 0.0), "S"),),
        e0=e0,
        u=u,
        v=v,
    )
    return animate(run, scene, *apex_angles(run, e0, u, v), playback_s=playback_s, autoplay=autoplay)


def step_moment_animation(
    J: float = 5e-4,
    J_e: float = 3e-4,
    spin_rpm: float = 3000.0,
    moment: float = 0.5,
    *,
    periods: float = 2.0,
    frames: int = 401,
    playback_s: float = 14.0,
    autoplay: bool = True,
) -> MotionAnimation:
    """(b) The balanced gyroscope under a constant moment ``moment`` (N·m) suddenly applied about −η at t = 0.

    The rotor and moment at the defaults of figure 2.8 (task 2.12's rotor, 3000 rpm, 0.5 N·m), M_y = −M as in
    :func:`gyrolab.course.experiments.step_nutation`: the apex first falls along the force (−ξ), then precesses toward
    the moment (−η), at right angles to the force, and nods while it precesses — the cycloid, ``periods`` nutation
    periods (claim 2-step-apex, gyrolab.course.claims).
    """
    J, J_e, moment, periods = (
        _positive(n, v) for n, v in (("J", J), ("J_e", J_e), ("moment", moment), ("periods", periods))
    )
    spin = _rad_per_s(_positive("spin_rpm", spin_rpm, "a positive rotor speed, rev/min"))
    frames = _frames(frames)
    model = balanced_gyroscope().bind(J=J, J_e=J_e, M_y=-moment)
    t_end = periods * 2 * math.pi * J_e / (J * spin)
    run = simulate(model, model.initial_state(gamma_dot=spin), (0.0, t_end), n_points=frames)
    e0, u, v = (0.0, 0.0, 1.0), (0.0, -1.0, 0.0), (1.0, 0.0, 0.0)
    scene = Scene(
        "rotor",
        "Раптово прикладений сталий момент: прецесія з нутацією (циклоїда)",
        "відхилення до −η (прецесія)",
        "відхилення до ξ",
        subtitle=_ROTOR_TEXT.format(J=_number(J), J_e=_number(J_e), n=_number(spin_rpm, 4))
        + f", момент M = {_number(moment)} Н·м навколо −η",
        axes=_FIXED_AXES,
        arrows=(((0.0, -1.0, 0.0), "M"),),
        e0=e0,
        u=u,
        v=v,
    )
    return animate(run, scene, *apex_angles(run, e0, u, v), playback_s=playback_s, autoplay=autoplay)


def gyropendulum_animation(
    J: float = 5e-4,
    J_e: float = 4e-4,
    m: float = 0.5,
    l: float = 0.02,
    g: float = 9.8062,
    spin_rpm: float = 600.0,
    tilt: float = 0.1,
    *,
    slow_periods: float = 2.0,
    frames: int = 801,
    playback_s: float = 20.0,
    autoplay: bool = True,
) -> MotionAnimation:
    """(c) The gyropendulum released at rest tilted by ``tilt`` (rad):
    the slow precession and the fast nutation together.

    The body of ``simulation_plots.formula_error("gyropendulum")`` (J, J_e kg·m², m kg, l m, g m/s²); at 600 rpm the
    fast frequency is about 19 times the slow one, so both show.  Oscillation angles δ₁, δ₂ (the figure axis is the
    vertical ξ, pointing down, at rest); the run lasts ``slow_periods`` periods of the slow mode (4.2) ω₁ ≈ mgl/H.
    """
    J, J_e, m, l, g, tilt, slow_periods = (
        _positive(n, v)
        for n, v in (
            ("J", J),
            ("J_e", J_e),
            ("m", m),
            ("l", l),
            ("g", g),
            ("tilt", tilt),
            ("slow_periods", slow_periods),
        )
    )
    if tilt >= 1.0:
        raise ValueError(
            f"tilt = {tilt:g}: expected a tilt below 1 rad (the apex angles need the axis below the horizon)"
        )
    spin = _rad_per_s(_positive("spin_rpm", spin_rpm, "a positive rotor speed, rev/min"))
    frames = _frames(frames)
    model = gyropendulum().bind(J=J, J_e=J_e, m=m, l=l, g=g)
    slow = linear_modes(model, model.initial_state(varphi_dot=spin))[0][0]  # ω₁ of the linearised equations
    t_end = slow_periods * 2 * math.pi / slow
    run = simulate(model, model.initial_state(delta_1=tilt, varphi_dot=spin), (0.0, t_end), n_points=frames)
    e0, u, v = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
    scene = Scene(
        "rotor",
        "Гіромаятник: повільна прецесія і швидка нутація",
        "відхилення до η",
        "відхилення до ζ",
        subtitle=(
            f"J = {_number(J)} кг·м², Jₑ = {_number(J_e)} кг·м², m = {_number(m)} кг, l = {_number(l)} м, "
            f"n = {_number(spin_rpm, 4)} об/хв; відпущено з нахилом {_number(tilt)} рад"
        ),
        world=((0.0, 0.0, 1.0), (0.0, 1.0, 0.0), (-1.0, 0.0, 0.0)),
        axes=(((1.0, 0.0, 0.0), "ξ (вертикаль, униз)"), ((0.0, 1.0, 0.0), "η"), ((0.0, 0.0, 1.0), "ζ")),
        e0=e0,
        u=u,
        v=v,
        centre=0.62,
    )
    return animate(run, scene, *apex_angles(run, e0, u, v), playback_s=playback_s, autoplay=autoplay)


#: The gimbals of ``simulation_plots.formula_error("gimbal")`` (kg·m²).
GIMBALS = {"J_2X": 4e-5, "J_1X": 2e-5, "J_1Y": 3e-5, "J_1Z": 1.5e-5}


def gimbal_animation(
    spin_rpm: float = 20000.0,
    beta0: float = 0.5,
    kick: float = 50.0,
    *,
    J: float = 1e-4,
    J_e: float = 6e-5,
    inertias: dict | None = None,
    periods: float = 16.0,
    frames: int = 641,
    playback_s: float = 16.0,
    autoplay: bool = True,
) -> MotionAnimation:
    """(d) The gimbal gyroscope at β = ``beta0`` (rad) given a rate ``kick`` (rad/s) about the outer axis:
    nutation and drift.

    The gimbals and rotor of ``simulation_plots.formula_error("gimbal")`` (``inertias``: J_2X, J_1X, J_1Y, J_1Z; J, J_e,
    kg·m²), started as :func:`gyrolab.course.experiments.gimbal_nutation` starts it (H = J·Ω).  Both rings nod at the
    nutation frequency while the outer one drifts (the Magnus drift (4.9)); ``periods`` nutation periods (4.4).
    """
    inertias = dict(GIMBALS if inertias is None else inertias)
    J, J_e, periods = (_positive(n, v) for n, v in (("J", J), ("J_e", J_e), ("periods", periods)))
    beta0, kick = _finite("beta0", beta0), _finite("kick", kick)
    if abs(beta0) >= 1.4:
        raise ValueError(f"beta0 = {beta0:g}: expected |β₀| < 1.4 rad (at 90° the gimbals lock)")
    spin = _rad_per_s(_positive("spin_rpm", spin_rpm, "a positive rotor speed, rev/min"))
    frames = _frames(frames)
    model = gimbal_model().bind(J=J, J_e=J_e, **inertias)
    # the nutation period from (4.4) with the corrected J₂, as the chapter's formulas give it at β₀
    lam = gimbal_formulas(inertias, J, J_e, J * spin, beta0, abs(kick))["lambda"]
    t_end = periods * 2 * math.pi / lam
    run = simulate(
        model,
        model.initial_state(beta=beta0, alpha_dot=kick, gamma_dot=spin - kick * math.sin(beta0)),
        (0.0, t_end),
        n_points=frames,
    )
    scene = Scene(
        "gimbal",
        "Гіроскоп у кардановому підвісі: нутація і дрейф",
        "α (зовнішня рамка)",
        "β − β₀ (внутрішня рамка)",
        subtitle=(
            f"J = {_number(J)} кг·м², Jₑ = {_number(J_e)} кг·м², n = {_number(spin_rpm, 4)} об/хв, β₀ = "
            f"{_number(beta0)} рад; поштовх α̇(0) = {_number(kick)} рад/с"
        ),
        axes=(((1.0, 0.0, 0.0), "ξ (зовнішня вісь)"), ((0.0, 1.0, 0.0), "η"), ((0.0, 0.0, 1.0), "ζ")),
        beta0=beta0,
    )
    return animate(run, scene, run["alpha"], run["beta"] - beta0, playback_s=playback_s, autoplay=autoplay)


def gyrocompass_animation(
    H: float = 3.0,
    m: float = 0.5,
    l: float = 0.02,
    g: float = 9.8062,
    omega: float = 7.292e-5,
    latitude_deg: float = 45.0,
    R: float = 6.378e6,
    V_N: float = 0.0,
    offset_deg: float = 1.0,
    *,
    periods: float = 2.0,
    frames: int = 481,
    playback_s: float = 20.0,
    autoplay: bool = True,
) -> MotionAnimation:
    """(e) The pendulous gyrocompass started ``offset_deg`` east of its equilibrium: its axis swings about the meridian.

    The compass of ``simulation_plots.formula_error("gyrocompass")`` (m kg, l m, g m/s², the Earth's ω rad/s and R m,
    latitude 45°) with H = 3 N·m·s: a period of about 80 min.  The model has no damping (the precession equations of
    :func:`gyrolab.mechanics.models.pendulous_gyrocompass`), so the axis swings about the equilibrium — the meridian,
    tilted slightly up — with a constant amplitude; a real compass damps the swing.  ``periods`` periods.
    """
    H, m, l, g, omega, R, periods = (
        _positive(n, v)
        for n, v in (("H", H), ("m", m), ("l", l), ("g", g), ("omega", omega), ("R", R), ("periods", periods))
    )
    latitude_deg, V_N, offset_deg = (
        _finite("latitude_deg", latitude_deg),
        _finite("V_N", V_N),
        _finite("offset_deg", offset_deg),
    )
    if not abs(latitude_deg) < 80:
        raise ValueError(
            f"latitude_deg = {latitude_deg:g}: expected a latitude within ±80° (a gyrocompass loses the "
            "meridian near the poles)"
        )
    if not 0 < abs(offset_deg) <= 20:
        raise ValueError(f"offset_deg = {offset_deg:g}: expected a start 0 < |offset| ≤ 20° off the equilibrium")
    frames = _frames(frames)
    model = pendulous_gyrocompass().bind(
        H=H, m=m, g_pl=g, l=l, omega_pl=omega, R_pl=R, varphi=math.radians(latitude_deg), V_N=V_N
    )
    y_eq = equilibrium(model, np.zeros(2), rate_scale=omega)
    t_end = periods * 2 * math.pi / linear_modes(model, y_eq)[0][0]  # the linear period (the Jacobian's)
    run = simulate(model, y_eq + np.array([math.radians(offset_deg), 0.0]), (0.0, t_end), n_points=frames)
    scene = Scene(
        "compass",
        "Маятниковий гірокомпас: головна вісь коливається навколо меридіана",
        "азимут α (на схід)",
        "нахил β (північ угору)",
        subtitle=(
            f"H = {_number(H)} Н·м·с, m = {_number(m)} кг, l = {_number(l)} м, широта {_number(latitude_deg)}°, "
            f"{symbol('V_N').text} = {_number(V_N)}\u00a0м/с; старт за {_number(offset_deg)}° на схід від рівноваги; "
            "без загасання"
        ),
        world=((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
        marker=(float(y_eq[0]), float(y_eq[1])),
        marker_label="рівновага",
        equal_aspect=False,
    )
    return animate(run, scene, run["alpha"], run["beta"], playback_s=playback_s, autoplay=autoplay)

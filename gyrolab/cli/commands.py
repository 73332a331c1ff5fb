"""The command line: ``python -m gyrolab list | solve | formula | assign | student-edition | grade | cache | lab``.

* ``list`` — every task with its variants;
* ``solve TASK [--variant V]`` — the worked solution of one variant as text (symbolic
  results element by element, in Unicode mathematics);
* ``formula NUMBER [--section S] [--code]`` or ``formula --list`` — one numbered equation of the practicum
  (``4.9``) or formula-sheet entry (``СЗГ``): the relation, its unit, domain and condition, where the
  book has it and which tasks use it (with ``--code``, the functions of gyrolab that implement it); or the whole
  index (:mod:`gyrolab.course.formulas`);
* ``assign GROUP.csv --tasks 1.1,2.12 --seed 7 --out DIR [--sheet SHEET] [--overwrite]`` — variants for
  a group (:mod:`gyrolab.teach.handout.assign`; the list as CSV or .xlsx, :mod:`gyrolab.teach.formats.group`, how
  it was read said in the summary): the students' sheets in ``DIR/для_студентів`` and the answer key in
  ``DIR/для_викладача`` (:mod:`gyrolab.teach.handout.folder`);
* ``student-edition --out DIR [--overwrite]`` — the chapter notebooks without worked
  solutions, with self-checks (:mod:`gyrolab.teach.passes.student_edition`);
* ``grade SUBMISSIONS --assignment DIR --out DIR [--answers FORM.csv] [--owner FILE=ID] [--teams] [--overwrite]`` — the
  submitted personal notebooks (a folder, or Moodle's «Download all submissions» zip) and answer forms judged
  against the assignment (:mod:`gyrolab.teach.grading.grade`): ``gradebook.csv`` (for Moodle's import),
  ``gradebook-answers.csv``, ``gradebook.html``, a feedback file per student and, for Moodle's submissions, the
  feedback zip Moodle takes back, in ``DIR`` (:mod:`gyrolab.teach.grading.gradebook`); every file that could not be
  graded, and why, is a line of the report (status 0 all the same);
* ``cache [--clear]`` — where the derivation cache is and what it holds, or empty it
  (:mod:`gyrolab.core.cache`);
* ``hub warm NOTEBOOKS --cache DIR``, ``hub handout ASSIGNMENT --homes HOMES``, ``hub collect ASSIGNMENT --homes
  HOMES --out DIR [--overwrite]`` —
  a group on a JupyterHub (:mod:`gyrolab.teach.hub`): the shared derivation cache warmed read-only, each student's
  personal folder copied into their home (never over a file), and their notebooks collected back, as data, into a
  folder ``grade`` reads;
* ``lab [ТЕКА] [-- JUPYTERLAB'S OPTIONS]`` — JupyterLab on a student's folder, in Ukrainian, with the workbook's
  settings (:mod:`gyrolab.cli.lab`); its status is JupyterLab's.

Everything it writes is Ukrainian: the help and argparse's own usage and errors (:mod:`gyrolab.cli.argparse_uk`,
a gettext catalogue), its summaries and its errors, whose numerals agree with their nouns
(:func:`gyrolab.core.notation.words.counted`); formulas are Unicode mathematics
(:func:`gyrolab.core.notation.expressions.expression_text`), numbers as a Ukrainian reader writes them.  A task or
a variant that does not exist is named with what exists, in Ukrainian, before anything is computed; an error of
the operating system is named in Ukrainian too (:func:`gyrolab.core.folders.system_message`).

Exit status: 0 on success, 2 for a usage error (argparse's convention), 1 for a data
error (unknown task or variant, malformed group list, existing output folder…), with a
one-line message on stderr and no traceback.  :func:`main` returns the status instead of
exiting, so that it can be called in-process.  A reader that goes away early (``... | head``) stops the output
quietly, with status 1.  An output whose encoding cannot show Ukrainian (``PYTHONIOENCODING=ascii``, a Latin-1
terminal) gets what it cannot show as ``\\u`` escapes rather than an error half-way.

Examples
--------
>>> main(["solve", "1.3"])  # doctest: +ELLIPSIS
Задача 1.3 — суцільна куля
Дано:
...
0
>>> main(["solve", "9.9"])
1
"""

from __future__ import annotations

import argparse
import io
import os
import re
import sys
import textwrap

from gyrolab.cli.argparse_uk import UkrainianArgumentParser
from gyrolab.cli.interrupt import interrupted
from gyrolab.cli.lab import check_folder, run_lab
from gyrolab.core import cache
from gyrolab.core.folders import system_message
from gyrolab.core.formula import NOTES
from gyrolab.core.notation.expressions import expression_text
from gyrolab.core.notation.locale import grouped
from gyrolab.core.notation.numbers import reader_number
from gyrolab.core.notation.symbols import symbol
from gyrolab.core.notation.tex import plain_text
from gyrolab.core.notation.units import unit_text
from gyrolab.core.notation.words import counted
from gyrolab.course import formulas as index
from gyrolab.course.registry import all_tasks
from gyrolab.present.views import SolutionView
from gyrolab.teach.handout.assign import choices_text, find_task, find_variant, starred_note, variant_name
from gyrolab.teach.typed.answers import solution_answers

__all__ = ["main"]

PROG = "python -m gyrolab"
#: Where an output folder may not be (gyrolab.core.folders.check_target), as the help says it.
_OUT_RULE = (
    "ТЕКА не може бути текою копії проєкту gyrolab чи однією з її власних тек (пакета, блокнотів книжки, тестів, "
    "середовища, зібраної книжки…), лежати в них чи містити їх; нова тека деінде в копії проєкту — можна."
)


# --------------------------------------------------------------------- arguments


def _task_list(text: str) -> list[str]:
    """``"1.1,2.12, 2.8"`` → ``["1.1", "2.12", "2.8"]``; an empty item is a usage error."""
    items = [item.strip() for item in text.split(",")]
    if not text.strip() or any(not item for item in items):
        raise argparse.ArgumentTypeError(
            f"потрібні номери задач через кому, наприклад 1.1,2.12,2.8; отримано «{text:.80}»"
        )
    return items


def _seed(text: str) -> int:
    """The seed of ``assign``: a whole number (``7``, ``-3``)."""
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"зерно має бути цілим числом, наприклад 7; отримано «{text:.80}»") from None


#: The modes of ``assign --mode``, as a teacher types them (the record's names too, for scripts).
_MODES = {"самоперевірка": "practice", "practice": "practice", "контрольна": "test", "test": "test"}


def _mode(text: str) -> str:
    """``assign --mode``: ``самоперевірка`` (``practice``) or ``контрольна`` (``test``), in any letter case."""
    mode = _MODES.get(text.strip().casefold())
    if mode is None:
        raise argparse.ArgumentTypeError(f"режим — «самоперевірка» (типово) або «контрольна», а не «{text:.40}»")
    return mode


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``python -m gyrolab``: its help, usage and errors in Ukrainian."""
    parser = UkrainianArgumentParser(
        prog=PROG,
        description="gyrolab: задачі практикуму КПІ «Основи теорії чутливих елементів систем орієнтації» — "
        "покрокові розв’язки, а також варіанти з ключами відповідей для групи студентів.",
        epilog=f"Параметри кожної команди: {PROG} КОМАНДА --help.",
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="КОМАНДА")

    commands.add_parser(
        "list",
        help="перелік задач і їхніх варіантів",
        description="Показати кожну задачу з її варіантами — тим, що можна дати параметру --variant команди 'solve'.",
    )

    solve = commands.add_parser(
        "solve",
        help="покроковий розв’язок одного варіанта задачі",
        description="Показати покроковий розв’язок одного варіанта задачі: дані, кроки, результати й поруч — "
        "відповіді, надруковані в практикумі.",
    )
    solve.add_argument("task", metavar="ЗАДАЧА", help="номер задачі, наприклад 2.12")
    solve.add_argument(
        "--variant",
        "-v",
        metavar="ВАРІАНТ",
        help="номер або назва варіанта (див. 'list'); для задачі з одним варіантом його можна не вказувати",
    )

    formula = commands.add_parser(
        "formula",
        help="пронумерована формула практикуму або запис опорного конспекту",
        description="Показати одне пронумероване рівняння практикуму (наприклад, 4.9) або один запис опорного "
        "конспекту (за ключем, наприклад СЗГ): співвідношення, одиницю, допустимі значення й умову, де його наведено "
        "в книжці й у яких задачах застосовано; з --list — увесь покажчик.",
        epilog="Деякі номери практикум друкує у двох розділах: тоді показано обидва записи, якщо --section не "
        "вибирає один.",
    )
    which = formula.add_mutually_exclusive_group(required=True)
    which.add_argument(
        "number",
        nargs="?",
        metavar="НОМЕР",
        help="номер рівняння, як його надруковано (4.9), або ключ опорного конспекту (СЗГ)",
    )
    which.add_argument(
        "--list", action="store_true", help="показати всі пронумеровані рівняння, записи конспекту й формули без номера"
    )
    formula.add_argument(
        "--section", metavar="РОЗДІЛ", help="розділ — для номера, який практикум друкує двічі (наприклад, 2.3.1)"
    )
    formula.add_argument(
        "--code",
        action="store_true",
        help="показати й функції gyrolab, що реалізують і перевіряють кожну формулу (для того, хто супроводжує код)",
    )

    assign = commands.add_parser(
        "assign",
        help="розподілити варіанти в групі; записати аркуші й ключ відповідей",
        description="Дати кожному студентові зі списку групи по одному варіанту кожної задачі (рівномірно; сусіди за "
        "списком мають різні варіанти; те саме зерно дає той самий розподіл) і записати в ТЕКУ дві теки: "
        "ТЕКА/для_студентів, щоб роздати, — аркуш кожного студента (HTML і Markdown, без відповідей), усі аркуші в "
        "одному файлі sheets.html для друку й персональні блокноти; ТЕКА/для_викладача, щоб залишити собі, — ключ "
        "відповідей (key.csv, key.html), таблицю варіантів (variants.csv, variants.xlsx) і запис завдання "
        "(assignment.json), який читає команда 'grade'.",
        epilog="ГРУПА — список групи: файл CSV (UTF-8, UTF-16 чи cp1251; розділювач — кома, крапка з комою чи "
        "табуляція) або книга електронної таблиці .xlsx (перший аркуш чи --sheet). Рядок заголовка називає стовпець "
        "імен (ПІБ, Прізвище та ім’я, Студент… або окремо Прізвище, Ім’я, По батькові) і/або стовпець "
        "ідентифікаторів (ID, Номер залікової книжки…; без нього — електронна пошта); «№» — номер рядка, не "
        "ідентифікатор; далі по одному студентові в рядку. Список учасників, завантажений з Moodle, підходить як є. "
        + _OUT_RULE
        + " Усе записується спершу окремо й переноситься в ТЕКУ наприкінці: "
        "якщо станеться помилка, ТЕКА залишиться такою, як була.",
    )
    assign.add_argument("group", metavar="ГРУПА", help="список групи (CSV або .xlsx)")
    assign.add_argument(
        "--sheet",
        metavar="АРКУШ",
        help="аркуш книги .xlsx, на якому список групи: його назва або номер від 1 (типово — перший)",
    )
    assign.add_argument(
        "--tasks", "-t", required=True, type=_task_list, metavar="Т1,Т2,…", help="номери задач через кому"
    )
    assign.add_argument(
        "--seed",
        "-s",
        required=True,
        type=_seed,
        metavar="ЗЕРНО",
        help="ціле число — зерно генератора: те саме зерно дає ті самі варіанти",
    )
    assign.add_argument(
        "--out",
        "-o",
        required=True,
        metavar="ТЕКА",
        help="тека для для_студентів/ і для_викладача/ (її не має існувати, якщо не вказано --overwrite)",
    )
    assign.add_argument(
        "--overwrite",
        action="store_true",
        help="замінити те, що записала в ТЕКУ попередня команда 'assign' (файли з її переліку, якщо "
        "їх не змінено); ваші власні файли в ТЕЦІ залишаються",
    )
    assign.add_argument(
        "--mode",
        type=_mode,
        default="practice",
        metavar="РЕЖИМ",
        help="самоперевірка (типово) — персональні блокноти із самоперевіркою; контрольна — у блокнотах немає "
        "самоперевірки, відповіді студент пише в клітинки відповідей, які читає 'grade', і блокноти працюють у "
        "будь-якому Jupyter без gyrolab",
    )
    assign.add_argument(
        "--no-hints",
        dest="hints",
        action="store_false",
        help="без підказок: самоперевірка й відгуки кажуть лише «правильно» чи «неправильно», не називаючи "
        "ймовірної помилки (об/хв замість рад/с, множник 2π, знак…); сторінка групи для викладача все одно "
        "рахує помилки",
    )
    assign.add_argument(
        "--fresh-variants",
        dest="fresh",
        action="store_true",
        help="власні варіанти: у кожній задачі з числовими даними (2.8–2.13, 4.1, 4.9, 5.1–5.4) кожен студент "
        "отримує дані, яких немає ні в кого з групи й ні в практикумі («ф7» — власний варіант студента №7), у "
        "межах даних практикуму з запасом 20 %%; задачі, варіанти яких — планети, тіла чи послідовності поворотів, "
        "роздаються з практикуму, як завжди",
    )

    student = commands.add_parser(
        "student-edition",
        help="записати блокноти розділів без розв’язків, із самоперевіркою",
        description="Записати студентське видання блокнотів розділів: клітинки з розв’язками вилучено, на їхньому "
        "місці — самоперевірка, виводів немає; видання не записується, якщо хоч одна відповідь залишилася б видимою. "
        + _OUT_RULE
        + " (Блокноти книжки — це блокноти викладача.)",
    )
    student.add_argument(
        "--out",
        "-o",
        required=True,
        metavar="ТЕКА",
        help="тека для видання (її не має існувати, якщо не вказано --overwrite)",
    )
    student.add_argument(
        "--overwrite",
        action="store_true",
        help="замінити блокноти, які записала в ТЕКУ попередня команда 'student-edition' (якщо їх не "
        "змінено); ваші власні файли залишаються",
    )

    grade = commands.add_parser(
        "grade",
        help="оцінити здані блокноти; записати журнал оцінок і відгуки",
        description="Оцінити персональні блокноти, які здали студенти (і форми відповідей): кожен блокнот "
        "зіставляється зі студентом за його метаданими, а якщо шлях до файлу називає студента (тека Moodle, Ваша "
        "тека чи назва файлу з ПІБ або ID), — то й за шляхом: блокнот одного студента в теці іншого — конфлікт, "
        "його не оцінено ні для кого, доки Ви не вирішите (--owner). Кожну відповідь, записану самоперевіркою, "
        "перевіряється наново для варіанта цього студента. У ТЕКУ записуються gradebook.csv (для імпорту в Moodle: "
        "ID, ПІБ, оцінка кожної задачі від 0 до 100 і «Разом» — середнє задач, кожна задача важить однаково; хто "
        "нічого не здав — порожні клітинки; крапка з комою, UTF-8 з BOM), gradebook-answers.csv (кожна відповідь: "
        "оцінка, введене, спроби, названа помилка), gradebook.html (таблиця, максимуми, перелік проблем), "
        "gradebook-group.html і такий самий PDF для друку — картина групи перед наступним заняттям (скільки "
        "правильних, неточних, неправильних і відсутніх відповідей у кожній задачі, найчастіші помилки, однакові "
        "неправильні відповіді, спроби), відгуки/ — відгук кожному "
        "студентові: що правильно і що повторити, без правильних значень, — а для робіт із Moodle ще й "
        "відгуки-Moodle.zip для «Завантажити кілька файлів відгуків у zip». Блокноти читаються як дані: "
        "нічого в них не виконується, з архіву нічого не розпаковується на диск.",
        epilog="ЗДАНІ — тека або zip-архів «Завантажити всі подання» з Moodle: кожен файл .ipynb у них — блокнот; "
        "власні файли Moodle (onlinetext.html) пропускаються мовчки. Форми відповідей (CSV зі стовпцями ПІБ і/або "
        "ID, задача, величина, відповідь і, за бажання, варіант; роздільник — кома або крапка з комою) подавайте "
        "окремо параметром --answers: CSV серед зданих файлів не читається. Файл, який не вдалося оцінити "
        "(непрочитний, не блокнот, іншого завдання, невідомого студента, конфлікт власника, дублікат…), названо в "
        "підсумку й у gradebook.html, а решту оцінено: код завершення 0. ТЕКА не може бути текою ЗДАНІ, лежати в ній "
        "чи бути текою проєкту.",
    )
    grade.add_argument("submissions", metavar="ЗДАНІ", help="тека зданих блокнотів або zip-архів із Moodle")
    grade.add_argument(
        "--assignment",
        "-a",
        required=True,
        metavar="ЗАВДАННЯ",
        help="тека, яку записала команда 'assign' (або її файл для_викладача/assignment.json)",
    )
    grade.add_argument(
        "--out",
        "-o",
        required=True,
        metavar="ТЕКА",
        help="тека для журналу й відгуків (її не має існувати, якщо не вказано --overwrite)",
    )
    grade.add_argument(
        "--answers",
        action="append",
        default=[],
        metavar="ФОРМА.csv",
        help="форма відповідей (CSV) поза текою ЗДАНІ; параметр можна повторювати",
    )
    grade.add_argument(
        "--owner",
        action="append",
        default=[],
        metavar="ФАЙЛ=ID",
        help="Ваше рішення, чий файл (ФАЙЛ — як його названо у звіті; ID, ПІБ або № студента у списку): оцінити "
        "його для цього студента, хоч шлях і називає іншого; ФАЙЛ=- — не оцінювати ні для кого; замість файлу можна "
        "назвати теку (теку Moodle, ПІБ у якій не такі, як у списку) — для всіх файлів у ній; параметр можна "
        "повторювати",
    )
    grade.add_argument(
        "--teams",
        action="store_true",
        help="подання в Moodle командні («Подання в групах»): теки Moodle названо за командами, а не за студентами, "
        "тож кожен блокнот оцінюється для студента, якого називають його метадані; відгуків для Moodle не записано",
    )
    grade.add_argument(
        "--overwrite",
        action="store_true",
        help="замінити те, що записала в ТЕКУ попередня команда 'grade' (якщо не змінено); ваші власні файли "
        "залишаються",
    )

    cache_command = commands.add_parser(
        "cache",
        help="показати або очистити кеш виведень",
        description="Показати, де лежить кеш виведень (змінні середовища GYROLAB_CACHE_DIR і GYROLAB_CACHE=off) і що "
        "в ньому; --clear вилучає всі збережені виведення.",
    )
    cache_command.add_argument("--clear", action="store_true", help="вилучити всі збережені виведення")

    hub = commands.add_parser(
        "hub",
        help="група на JupyterHub: роздати персональні теки в домашні теки й зібрати роботи",
        description="Група на JupyterHub кафедри. Користувач JupyterHub — студент, ID якого у списку групи є його "
        "логіном (великі й малі літери не важать; для ID — адреси електронної пошти підходить і частина до «@»). "
        "'hub handout' копіює персональну теку кожного студента (для_студентів/NN_…/) у його домашню теку, не "
        "замінюючи жодного наявного файлу; 'hub collect' збирає блокноти з домашніх тек у теку ЗДАНІ для 'grade' — "
        "кожен у теку того студента, з чиєї домашньої теки його взято. Блокноти читаються як дані: нічого не "
        "виконується, посилання не відкриваються. Користувачів, яких не зіставлено зі студентами, і студентів без "
        "користувача названо в підсумку.",
    )
    hub_commands = hub.add_subparsers(dest="hub_command", required=True, metavar="ДІЯ")
    handout = hub_commands.add_parser(
        "handout",
        help="скопіювати персональні теки студентів у їхні домашні теки",
        description="Скопіювати персональну теку кожного студента з ЗАВДАННЯ/для_студентів/ у його домашню теку "
        "(ДОМАШНІ/<логін>/NN_…/). Наявний файл ніколи не замінюється: змінений студентом блокнот залишається, "
        "вилучений — з’являється знову.",
    )
    collect = hub_commands.add_parser(
        "collect",
        help="зібрати блокноти студентів з їхніх домашніх тек для 'grade'",
        description="Зібрати всі блокноти (.ipynb) кожного студента з його домашньої теки в ТЕКУ/NN_…/ — теку, яку "
        "читає 'grade': шлях називає студента, з чиєї домашньої теки взято блокнот, тож блокнот, скопійований у "
        "теку одногрупника, 'grade' знайде як конфлікт власника. Посилання не відкриваються, приховані теки "
        "(.ipynb_checkpoints тощо) пропускаються, файл понад 20 МБ не читається. " + _OUT_RULE,
    )
    warm = hub_commands.add_parser(
        "warm",
        help="прогріти спільний кеш виведень для всіх користувачів і зробити його лише для читання",
        description="Виконати блокноти викладача (розділи книжки: ТЕКА book) з кешем виведень у теці КЕШ, щоб "
        "ядра студентів лише читали готові виведення, і зняти з КЕШУ дозвіл на запис для всіх. Виконані копії "
        "блокнотів не зберігаються. Прогрівайте тим самим встановленням, яким працюють сервери студентів, і знову "
        "після кожного оновлення.",
    )
    warm.add_argument("notebooks", metavar="БЛОКНОТИ", help="блокнот .ipynb або тека з блокнотами (наприклад, book)")
    warm.add_argument(
        "--cache",
        required=True,
        metavar="КЕШ",
        help="тека спільного кешу (та сама, що GYROLAB_CACHE_DIR серверів студентів)",
    )
    for action in (handout, collect):
        action.add_argument(
            "assignment",
            metavar="ЗАВДАННЯ",
            help="тека, яку записала команда 'assign' (з для_студентів/ і для_викладача/)",
        )
        action.add_argument(
            "--homes",
            required=True,
            metavar="ДОМАШНІ",
            help="тека домашніх тек користувачів JupyterHub: домашня тека кожного — ДОМАШНІ/<логін> (наприклад, /home)",
        )
    collect.add_argument(
        "--out",
        "-o",
        required=True,
        metavar="ТЕКА",
        help="тека для зібраних блокнотів (її не має існувати, якщо не вказано --overwrite; не серед ДОМАШНІХ)",
    )
    collect.add_argument(
        "--overwrite",
        action="store_true",
        help="замінити те, що записала в ТЕКУ попередня команда 'hub collect' (якщо не змінено)",
    )

    lab = commands.add_parser(
        "lab",
        help="відкрити теку в JupyterLab українською (для студента)",
        description="Запустити JupyterLab на ТЕЦІ з налаштуваннями зошита: інтерфейс українською, без запитів про "
        "новини. Ваші власні налаштування JupyterLab зберігаються. JupyterLab працює, доки його не зупинити "
        "(Ctrl+C у цьому вікні або «Файл → Завершити роботу»).",
        epilog=f"Параметри після -- передаються самому JupyterLab, наприклад: {PROG} lab моя_тека -- --port=8890.",
    )
    lab.add_argument("folder", nargs="?", default=".", metavar="ТЕКА", help="тека з блокнотами (типово — поточна тека)")
    lab.add_argument("jupyter_options", nargs=argparse.REMAINDER, metavar="-- ПАРАМЕТРИ", help=argparse.SUPPRESS)
    return parser


# --------------------------------------------------------------------- tasks and variants


def _list(args, out) -> None:
    for task in all_tasks():
        print(f"{task.id:<5} {task.title_uk} ({counted(len(task.variants), 'варіант')})", file=out)
        names = [variant_name(task, v) for v in task.variants]
        print(textwrap.fill("; ".join(names), width=100, initial_indent="      ", subsequent_indent="      "), file=out)
    note = starred_note()
    if note:
        print(textwrap.fill(note.strip(), width=100), file=out)


def _solve(args, out) -> None:
    task = find_task(args.task)
    if args.variant is None:
        if len(task.variants) != 1:
            raise ValueError(
                f"задача {task.id} має {counted(len(task.variants), 'варіант')}: виберіть один параметром --variant "
                f"(є: {choices_text(task)})"
            )
        variant = task.variants[0]
    else:
        variant = find_variant(task, args.variant)
    solution = task.solve(variant)
    print(repr(SolutionView(task, solution)), file=out)
    symbolic = [a for a in solution_answers(task, solution) if a.kind == "expression"]
    if symbolic:
        print("Символьні результати:", file=out)
        for a in symbolic:
            print(f"  {a.caption} = {a.ours_text}", file=out)


# --------------------------------------------------------------------- formulas


def _text(text: str) -> str:
    """A course text (a description, a condition, a note) as plain text: its TeX and subscripts in Unicode."""
    return " ".join(plain_text(text).split()) if text else ""


def _tasks_text(item) -> str:
    used = index.tasks_using(item)
    return ", ".join(used) if used else "жодна (у покрокових розв’язках не застосовано)"


def _domain(f) -> str:
    """The values a formula's parameters may take, by the book's symbols: ``H > 0; |β*| < 90°``."""
    return "; ".join(index.DOMAIN_UK[rule].format(symbol(name).text) for name, rule in f.domain)


def _where(f) -> str:
    """Where the book has a formula: ``"(4.2), §4.1.1, точна форма…"``; ``""`` for gyrolab's own helper."""
    return ", ".join(
        part
        for part in (
            f"({f.number})" if f.number else "",
            f"§{f.section}" if f.section else "",
            f"задача {f.task}" if f.task else "",
            NOTES[f.note][0] if f.note else "",
        )
        if part
    )


def _relation(f) -> str:
    """``α̇ = −J₁a² tg β*/(2H cos β*)``: the formula in Unicode mathematics."""
    return f"{symbol(f.symbol).text} = {expression_text(f.expr)}"


def _formula_lines(f, several: bool) -> list[str]:
    """A formula of an entry; its tasks only when the entry has ``several`` formulas (else the
    entry's line says them)."""
    lines = [
        f"  {_relation(f)}",
        f"    що це: {_text(f.description_uk) or 'не описано'}",
        f"    одиниця: {unit_text(f.unit) or 'безрозмірна'}",
        f"    допустимі значення: {_domain(f) or 'без обмежень'}",
        f"    умова: {_text(f.condition_uk) or 'не вказано'}",
    ]
    if f.note:
        lines.append(f"    форма: {NOTES[f.note][0]}")
    if several:
        lines.append(f"    застосовано в задачах: {_tasks_text(f)}")
    return lines


def _implementation(entry, code: bool) -> str:
    """What in gyrolab states or checks an entry beyond its formulas: the functions with ``code``, else a count."""
    if not entry.implemented_by:
        return ""
    if code:
        return ", ".join(entry.implemented_by)
    return f"є в gyrolab ({counted(len(entry.implemented_by), 'функція')}; --code показує які)"


def _entry_lines(entry, code: bool = False) -> list[str]:
    title = f"«{entry.key}»" if entry.key else f"({entry.number})"
    lines = [
        f"{title} — {_text(entry.description_uk)}",
        f"  джерело: {_text(entry.where_uk)}",
        f"  задачі: {_tasks_text(entry)}",
    ]
    for f in entry.formulas:
        lines += _formula_lines(f, several=len(entry.formulas) > 1)
    implemented = _implementation(entry, code)
    if implemented:
        lines.append(f"  реалізація й перевірка: {implemented}")
    if not entry.formulas and not entry.implemented_by:
        lines.append("  реалізації в gyrolab немає")
    if entry.note_uk:
        lines.append(f"  примітка: {_text(entry.note_uk)}")
    return lines


def _entries(number: str):
    """The entries of an equation number or a formula-sheet key,
    or a ``ValueError`` in Ukrainian naming those there are."""
    try:
        return index.entries(number)
    except ValueError:
        pass
    entries = index.all_entries()
    keys = ", ".join(f"«{e.key}»" for e in entries if e.key)
    ranges = []
    for chapter in sorted({int(e.number.split(".")[0]) for e in entries if e.number}):
        last = max(int(e.number.split(".")[1]) for e in entries if e.number.split(".")[0] == str(chapter))
        ranges.append(f"({chapter}.1)–({chapter}.{last})")
    shown = " ".join(str(number).split())[:40]
    what = "рівняння" if re.fullmatch(r"\(?\s*\d+\.\d+\s*\)?", shown) else "ні рівняння, ні запису конспекту"
    raise ValueError(
        f"у практикумі немає {what} «{shown}»; рівняння мають номери {', '.join(ranges)}, "
        f"записи опорного конспекту — ключі {keys}"
    )


def _formula(args, out) -> None:
    if args.list:
        _formula_list(out, args.code)
        return
    found = _entries(args.number)
    if args.section is not None:
        chosen = tuple(e for e in found if e.section == args.section.strip())
        if not chosen:
            title = f"«{found[0].key}»" if found[0].key else f"({found[0].number})"
            where = (
                f"у §{', §'.join(e.section for e in found)}"
                if all(e.section for e in found)
                else "в опорному конспекті, без розділу"
            )
            raise ValueError(
                f"{title} не надруковано в розділі «{args.section.strip()[:40]}»; його надруковано {where}"
            )
        found = chosen
    if len(found) > 1:
        times = "двічі" if len(found) == 2 else f"{len(found)} рази"
        print(
            f"Номер ({found[0].number}) у практикумі надруковано {times}: §{', §'.join(e.section for e in found)}.",
            file=out,
        )
    for k, entry in enumerate(found):
        if k:
            print(file=out)
        print("\n".join(_entry_lines(entry, args.code)), file=out)


def _formula_list(out, code: bool = False) -> None:
    practicum = [e for e in index.all_entries() if not e.key]
    sheet = [e for e in index.all_entries() if e.key]
    numbers = len({e.number for e in practicum})
    print(
        f"Практикум: пронумеровані рівняння ({counted(len(practicum), 'запис')}, {counted(numbers, 'номер')})", file=out
    )
    for e in practicum:
        if e.formulas:
            what = "формули: " + ", ".join(
                symbol(f.symbol).text + (f" ({f.note})" if f.note else "") for f in e.formulas
            )
        else:
            what = f"реалізація: {_implementation(e, code)}" if e.implemented_by else "реалізації в gyrolab немає"
        again = f"; номер також у §{', §'.join(e.reused_in)}" if e.reused_in else ""
        print(
            f"({e.number}) §{e.section} — {_text(e.description_uk)}; {what}{again}; задачі: "
            f"{', '.join(index.tasks_using(e)) or '—'}",
            file=out,
        )
    print(f"Опорний конспект: записи без номерів, за ключами ({counted(len(sheet), 'запис')})", file=out)
    for e in sheet:
        print(f"«{e.key}» — {_text(e.description_uk)}; реалізація: {_implementation(e, code) or 'немає'}", file=out)
    loose = index.unnumbered_formulas()
    print(f"Формули без номера рівняння ({counted(len(loose), 'формула')})", file=out)
    for f in loose:
        what = _text(f.description_uk) or "не описано"
        unit = unit_text(f.unit) or "безрозмірна"
        print(
            f"{_relation(f)}, одиниця: {unit} — {what} ({_where(f) or 'допоміжна формула gyrolab'}); "
            f"задачі: {', '.join(index.tasks_using(f)) or '—'}",
            file=out,
        )


# --------------------------------------------------------------------- assign, student edition, grade


#: The vowels after which «і» becomes «й» before a consonant (the euphony of Ukrainian: «аркуші й блокноти»).
_VOWELS = frozenset("аеєиіїоуюяАЕЄИІЇОУЮЯ")
#: From this many students on, ``assign`` reports its progress on stderr (a line per quarter of the sheets).
_PROGRESS_FROM = 1000


def _progress_line(done: int, total: int) -> None:
    if done * 4 // total != (done - 1) * 4 // total:
        then = "; далі — ключ відповідей" if done == total else ""
        print(
            f"{PROG}: assign: записано аркушів — {grouped(str(done))} з {grouped(str(total))}{then}…",
            file=sys.stderr,
            flush=True,
        )


#: Names of a group file that name no group (``group.csv``): the record then names none.
_GENERIC_GROUP_FILES = frozenset(
    {"group", "groups", "list", "students", "participants", "група", "групи", "список", "студенти", "учасники"}
)


def _group_name(path: str) -> str:
    """The group's name for the record: the group file's name (``ЛА-31.csv`` → ``ЛА-31``), unless it is a generic one.

    >>> _group_name("списки/ЛА-31.csv"), _group_name("group.csv"), _group_name("Список_групи.xlsx")
    ('ЛА-31', '', '')
    """
    stem = os.path.splitext(os.path.basename(path))[0].strip()
    generic = {w for name in _GENERIC_GROUP_FILES for w in (name, f"список_{name}", f"список {name}")}
    return "" if stem.casefold() in generic or stem.casefold().replace(" ", "_") in generic else stem


def _assign(args, out) -> None:
    from gyrolab.teach.formats.group import read_group_list  # deferred: as above
    from gyrolab.teach.handout.assign import assign_variants  # deferred: `list` and `solve` need none of it
    from gyrolab.teach.handout.folder import STUDENTS_FOLDER, TEACHER_FOLDER, write_assignment  # deferred: as above

    tasks = [find_task(t) for t in args.tasks]
    group = read_group_list(args.group, args.sheet)
    students = group.students
    assignment = assign_variants(
        students, tasks, args.seed, group=_group_name(args.group), mode=args.mode, hints=args.hints, fresh=args.fresh
    )
    progress = _progress_line if len(students) >= _PROGRESS_FROM else None
    write_assignment(assignment, args.out, overwrite=args.overwrite, progress=progress)
    sheets = counted(len(students), "аркуш")
    print(
        f"Записано {sheets} {'й' if sheets[-1] in _VOWELS else 'і'} персональні блокноти в "
        f"{_shown_path(os.path.join(args.out, STUDENTS_FOLDER))} (роздати студентам), ключ відповідей і запис "
        f"завдання — в {_shown_path(os.path.join(args.out, TEACHER_FOLDER))} (залишити собі: його читає {PROG} "
        f"grade). Задачі: {', '.join(t.id for t in assignment.tasks)}; зерно: {args.seed}"
        + ("; контрольна: без самоперевірки, відповіді — у клітинках відповідей" if args.mode == "test" else "")
        + ("" if args.hints else "; без підказок про помилки")
        + (_fresh_summary(assignment) if args.fresh else "")
        + "."
        + f" Список групи прочитано як {group.form}.",
        file=out,
    )
    for note in group.notes:  # what was skipped, each with its line, and which column is the ID
        print(f"Список групи: {note}.", file=out)


def _fresh_summary(assignment) -> str:
    """«; власні варіанти — у задачах 2.12, 4.1» (or that no task has numeric data to draw)."""
    drawn = [t for t in (assignment.fresh or {}) if assignment.fresh[t]]
    if not drawn:
        return "; власних варіантів немає: жодна з задач не має числових даних, які можна змінити"
    return f"; власні варіанти — у {'задачі' if len(drawn) == 1 else 'задачах'} {', '.join(drawn)}"


def _student_edition(args, out) -> None:
    from gyrolab.teach.passes.student_edition import write_student_edition  # deferred: nbformat takes ~1 s

    written = write_student_edition(args.out, overwrite=args.overwrite)
    print(
        f"Записано {counted(len(written), 'блокнот')} студентського видання в {_shown_path(args.out)}: "
        f"{', '.join(p.name for p in written)}.",
        file=out,
    )


def _grade(args, out) -> None:
    from gyrolab.teach.grading.grade import grade_submissions  # deferred: `list` and `solve` need none of it
    from gyrolab.teach.grading.gradebook import gradebook_folder, write_files  # deferred: as above

    with gradebook_folder(args.out, args.submissions, overwrite=args.overwrite) as folder:  # refused before grading
        book = grade_submissions(args.submissions, args.assignment, args.answers, args.owner, teams=args.teams)
        write_files(folder, book)
    submitted = sum(s.submitted for s in book.students)
    n = len(book.students)
    what = f"групи {book.group}" if book.group else "завдання"
    moodle = " і відгуки-Moodle.zip" if book.participants else ""
    print(
        f"Оцінено роботи {what} (задачі {', '.join(book.tasks)}; завдання {book.assignment}): у списку "
        f"{counted(n, 'студент')}; прочитано {counted(book.notebooks, 'блокнот')}, з відповідями — "
        f"{grouped(str(book.answered))}"
        + (f", не оцінено ні для кого — {grouped(str(book.held))}" if book.held else "")
        + f"; здали роботу (хоча б одну відповідь) — {counted(submitted, 'студент')}. "
        "Записано "
        f"gradebook.csv, gradebook-answers.csv, gradebook.html, картину групи (gradebook-group.html і PDF для друку), "
        f"{counted(n, 'файл')} відгуків{moodle} у "
        f"{_shown_path(args.out)}.",
        file=out,
    )
    left_out = [s for s in book.students if not s.id.strip()]
    if left_out:
        print(
            f"Без ID у списку групи — {counted(len(left_out), 'студент')}: у gradebook.csv їх немає (Moodle не "
            "зіставив би таких рядків і зупинив би імпорт), їхні оцінки внесіть вручну (див. gradebook.html).",
            file=out,
        )
    if book.problems:
        print(f"{counted(len(book.problems), 'проблема')} (див. також gradebook.html):", file=out)
        for p in book.problems:
            print(f"  {p.line()}", file=out)


def _hub(args, out) -> None:
    from gyrolab.teach.hub.collect import collect  # deferred: only the hub's commands need it
    from gyrolab.teach.hub.handout import hand_out  # deferred: as above

    if args.hub_command == "warm":
        from gyrolab.teach.hub.warm import warm  # deferred: nbclient starts a kernel

        ran = warm(args.notebooks, args.cache)
        print(
            f"Кеш виведень {_shown_path(args.cache)} прогріто ({counted(len(ran), 'блокнот')} виконано) і зроблено "
            "лише для читання.",
            file=out,
        )
        return
    if args.hub_command == "handout":
        lines = hand_out(args.assignment, args.homes)
        print(f"Персональні теки роздано в домашні теки {_shown_path(args.homes)}:", file=out)
        for line in lines:
            print(f"  {line}", file=out)
        return
    result = collect(args.assignment, args.homes, args.out, overwrite=args.overwrite)
    print(
        f"Зібрано {counted(result.files, 'блокнот')} в {_shown_path(args.out)} (прочитано домашніх тек — "
        f"{result.homes}); оцініть їх: {PROG} grade {_shown_path(args.out)} --assignment "
        f"{_shown_path(args.assignment)} --out ТЕКА.",
        file=out,
    )
    lines = result.lines()
    if lines:
        print(f"Не зібрано чи не зіставлено ({len(lines)}):", file=out)
        for line in lines:
            print(f"  {line}", file=out)


# --------------------------------------------------------------------- the cache


def _cache_switch() -> None:
    """A ``GYROLAB_CACHE`` that is neither on nor off is named in Ukrainian (before the cache reads it)."""
    value = os.environ.get("GYROLAB_CACHE", "on")
    if value.strip().lower() not in ("", "on", "1", "true", "yes", "off", "0", "false", "no"):
        raise ValueError(
            f"змінна середовища має бути GYROLAB_CACHE=on або GYROLAB_CACHE=off (чи 1 або 0), а не «{value[:40]}»"
        )


def _cache(args, out) -> None:
    _cache_switch()
    try:
        info = cache.summary()
    except ValueError:  # the folder's «~» names a home folder that is not there (the switch is checked above)
        raise ValueError(
            "не вдалося знайти теку кешу виведень: домашньої теки, на яку вказує «~» у змінній середовища "
            "GYROLAB_CACHE_DIR чи XDG_CACHE_HOME, немає"
        ) from None
    if args.clear:
        if not info["on"]:
            raise ValueError("кеш виведень вимкнено (GYROLAB_CACHE=off): очищати нічого")
        removed = cache.clear()
        print(f"Вилучено {counted(removed, 'запис')} з кешу виведень {_shown_path(cache.cache_dir())}.", file=out)
        return
    if not info["on"]:
        print("Кеш виведень вимкнено (GYROLAB_CACHE=off): кожне виведення обчислюється наново.", file=out)
        return
    print(f"Кеш виведень: {_shown_path(info['root'])} (поточна версія коду — розділ {info['current']})", file=out)
    if not info["namespaces"]:
        print("  порожній", file=out)
    for name, (count, size) in info["namespaces"].items():
        mark = "  ← поточна версія коду" if name == info["current"] else ""
        print(f"  {name}: {counted(count, 'запис')}, {reader_number(str(round(size / 1024)))}\u00a0КіБ{mark}", file=out)


# --------------------------------------------------------------------- JupyterLab for a student


def _lab(args, out) -> int:
    folder, options = args.folder, list(args.jupyter_options)
    if options[:1] == ["--"]:
        options = options[1:]
    if folder.startswith("-"):  # `lab -- --port=8890`: argparse took JupyterLab's first option for the folder
        folder, options = ".", [folder, *options]
    folder = check_folder(folder)  # refused before anything starts
    print(f"JupyterLab відкриває теку {_shown_path(folder)} (українською); зупинити — Ctrl+C у цьому вікні.", file=out)
    out.flush()
    return run_lab(folder, options)


_COMMANDS = {
    "list": _list,
    "solve": _solve,
    "formula": _formula,
    "assign": _assign,
    "student-edition": _student_edition,
    "grade": _grade,
    "cache": _cache,
    "lab": _lab,
    "hub": _hub,
}


#: The commands whose output folder Ctrl+C leaves as it was (said after «перервано (Ctrl+C)»): it is written aside and
#: swapped in only at the end (:func:`gyrolab.core.folders.output_folder`).
_FOLDER_WRITERS = frozenset({"assign", "student-edition", "grade", "hub"})


def main(argv=None) -> int:
    """Run the command line with ``argv`` (``sys.argv[1:]`` by default); returns the exit status.

    Ctrl+C ends any command with one Ukrainian line on stderr and status 130 (:mod:`gyrolab.cli.interrupt`); a
    closed stdout (``>&-``) or a reader gone early (``| head -1``) is no crash (status 1, what was not shown is
    dropped), as Python's «Note on SIGPIPE» recommends.
    """
    parsed: dict = {}
    try:
        return _main(argv, parsed)
    except KeyboardInterrupt:
        return interrupted(note=_interrupted_note(parsed))


def _interrupted_note(parsed: dict) -> str:
    """What Ctrl+C left as it was, for the line :func:`interrupted` writes (``""`` when there is nothing to say)."""
    args = parsed.get("args")
    if getattr(args, "command", None) not in _FOLDER_WRITERS or not getattr(args, "out", None):
        return ""
    out = _shown_path(args.out, limit=200)
    return f"тека {out} залишилася такою, як була" if parsed["existed"] else f"теку {out} не створено"


def _main(argv, parsed: dict) -> int:
    closed = sys.stdout is None  # started with stdout closed (`>&-`): Python then has no sys.stdout at all
    if closed:
        sys.stdout = open(os.devnull, "w", encoding="utf-8")  # noqa: SIM115 -- lives as long as the process
    _escape_what_it_cannot_show(sys.stdout)  # before argparse, whose --help prints Ukrainian
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help (0) or a usage error (2): argparse has printed the message
        return int(exc.code or 0)
    parsed["args"], parsed["existed"] = args, bool(getattr(args, "out", None)) and os.path.lexists(args.out)
    try:
        status = _COMMANDS[args.command](args, sys.stdout)
        sys.stdout.flush()  # here, not at exit: a reader gone before the end is a broken pipe caught below
    except BrokenPipeError:  # the reader went away (`... | head`): stop quietly, as Unix tools do
        _discard_stdout()
        return 1
    except (ValueError, OSError) as exc:
        print(f"{PROG}: помилка: {_one_line(exc)}", file=sys.stderr)
        try:  # an output that failed (a full disk) would fail again at exit, with a second message
            sys.stdout.flush()
        except (OSError, ValueError):
            _discard_stdout()
        return 1
    if closed:
        print(
            f"{PROG}: стандартний вивід закрито, тож підсумку команди не показано (записане у файли — записано)",
            file=sys.stderr,
        )
        return 1
    return int(status or 0)


def _escape_what_it_cannot_show(stream) -> None:
    """Let ``stream`` write what its encoding cannot show (Ukrainian in ASCII, an undecodable byte of a path) as
    ``\\u`` escapes, instead of failing half-way through the output."""
    if isinstance(stream, io.TextIOWrapper) and stream.errors == "strict":
        try:
            stream.reconfigure(errors="backslashreplace")
        except (ValueError, OSError):  # closed, or a stream that cannot change: leave it
            pass


def _discard_stdout() -> None:
    """After a broken pipe or a failed write: what is still buffered for stdout goes to the null device, so that the
    exit does not fail on it."""
    try:
        fd = sys.stdout.fileno()
    except (OSError, ValueError):  # not a file (a notebook's or a test's stream): nothing is flushed at exit
        return
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, fd)
    os.close(null)


def _shown_path(path, limit: int | None = None) -> str:
    """A path as one line shows it: as it is, or quoted when it holds a line break, a tab or an undecodable byte;
    with ``limit``, at most that many characters (its start and its end)."""
    text = os.fsdecode(path) if isinstance(path, (str, bytes, os.PathLike)) else str(path)
    if not text.isprintable():
        text = repr(text)
    if limit is None or len(text) <= limit:
        return text
    return f"{text[: limit // 2]}…{text[-(limit // 2 - 1) :]}"


def _one_line(exc: BaseException) -> str:
    """An error as one line: an operating system's error by the file and what happened, in Ukrainian."""
    if isinstance(exc, OSError) and exc.errno is not None:
        text = system_message(exc)
        return f"{_shown_path(exc.filename, limit=200)}: {text}" if exc.filename else text
    if type(exc) is ValueError and str(exc) == "embedded null byte":  # Python's own, for a path holding \x00
        return "у назві файлу чи теки є нульовий символ (\\x00)"
    return " ".join(str(exc).split())

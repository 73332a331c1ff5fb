"""The student's first step, in Ukrainian: how to open one's folder, and what saving and renaming do.

One text, written here once, is read where a student looks first: the first cell of every personal notebook
(:mod:`.personal`) and the README's section for students (``tests/test_guide.py`` checks that the README holds
exactly :func:`student_guide`).  It says how to open the folder on a department JupyterHub and on one's own
computer -- two commands: get the workbook and its environment, then ``python -m gyrolab lab ТЕКА``
(:mod:`gyrolab.cli.lab`), which opens JupyterLab in Ukrainian -- and the rule for the answers: they belong to the
notebook that holds them, so «Зберегти як», a copy or a new name keep them, and the teacher grades every notebook
handed in, by the student written in it, never by its file name.

Examples
--------
>>> print(student_guide().splitlines()[0])
## Як відкрити свою теку
>>> student_guide(level=3).startswith("### Як відкрити свою теку")
True
"""

from __future__ import annotations

__all__ = ["GUIDE_TITLE", "student_guide"]

#: The guide's heading.
GUIDE_TITLE = "Як відкрити свою теку"

_BODY = """\
Від викладача ви отримуєте свою теку: у ній аркуш завдання і персональні блокноти (`chapter2.ipynb` тощо) з вашими
даними й самоперевіркою.

**На JupyterHub кафедри.** Ваш логін на JupyterHub — ваш ID зі списку групи. Якщо викладач роздав завдання через
JupyterHub, ваша тека (`01_Прізвище_Ім’я_ID` тощо) вже є у вашій домашній теці: відкрийте її на панелі файлів
ліворуч, а блокнот — подвійним клацанням. Якщо викладач і збирає роботи з JupyterHub, окремо здавати нічого не
треба: він забирає блокноти, збережені у вашій домашній теці, тож збережіть роботу (Ctrl+S) до строку. Якщо ж
теки там немає, перетягніть свою теку на панель файлів ліворуч (або завантажте її кнопкою «Вивантажити файли»).
Середовище на JupyterHub уже готове: інтерфейс українською, бібліотеку gyrolab встановлено.

**На власному комп’ютері** потрібні Python 3.11 і git. Дві команди:

1. Отримати зошит і його середовище (один раз; адресу зошита дає викладач):

   ```
   git clone АДРЕСА_ЗОШИТА gyrolab && cd gyrolab
   python -m venv .venv && .venv/bin/python -m pip install -r requirements.txt
   ```

2. Відкрити свою теку (щоразу, з теки `gyrolab`; ТЕКА — шлях до вашої теки):

   ```
   .venv/bin/python -m gyrolab lab ТЕКА
   ```

   JupyterLab відкриється в браузері українською; зупинити його — Ctrl+C у вікні команди.

Якщо команди `python` немає, пишіть `python3`; якщо теки `.venv/bin` немає, а є `.venv\\Scripts`, пишіть
`.venv\\Scripts\\python` замість `.venv/bin/python`.

Якщо перша клітинка блокнота повідомляє, що gyrolab не знайдено, блокнот відкрито поза середовищем зошита:
відкрийте його другою командою.

**Відповіді живуть у блокноті.** Кожну перевірену відповідь самоперевірка записує в той блокнот, у якому ви
працюєте. «Зберегти як», копія чи нова назва файлу зберігають відповіді, що є в цьому блокноті, — перейменовувати
безпечно. Збережіть блокнот (Ctrl+S), перш ніж закрити чи здати його. Викладач оцінює кожен зданий блокнот за
ім’ям студента, записаним у ньому, а не за назвою файлу: здайте той блокнот, у якому ваші відповіді.
"""


def student_guide(level: int = 2) -> str:
    """The guide as Markdown, its heading at ``level`` (2: ``## …``, as the README has it).

    >>> student_guide(0)
    Traceback (most recent call last):
    ...
    ValueError: the heading level is 0: allowed are 1 to 6
    """
    if not isinstance(level, int) or not 1 <= level <= 6:
        raise ValueError(f"the heading level is {level!r}: allowed are 1 to 6")
    return f"{'#' * level} {GUIDE_TITLE}\n\n{_BODY}"

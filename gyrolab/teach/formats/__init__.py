"""The practical's shared formats, written by handing out and read by the self-check and grading.

* :mod:`.practical` — the assignment record, a personal notebook's identity, the recorded answers, and their
  readers, which read submissions as data only;
* :mod:`.group` — the group list (a teacher's CSV file) parsed and checked;
* :mod:`.documents` — the frame of every document a teacher or a student gets: the course's name, the student's
  fields, Markdown escaping, the HTML page.

May import: gyrolab.present and below; nothing else of gyrolab.teach.
"""

"""The self-check's verdicts on a corpus of typed answers hold no reader-text defect."""

from strict import check
from surfaces import self_check_surface


def test_the_verdicts_a_student_reads():
    check("self-check", self_check_surface())

"""What ``assign`` and ``grade`` write — sheets, key, variant table, personal notebooks and their self-checks,
gradebook, feedback — holds no reader-text defect."""

from strict import check
from surfaces import teacher_files_surface


def test_the_files_a_teacher_and_the_students_get(tmp_path):
    check("teacher-files", teacher_files_surface(tmp_path))

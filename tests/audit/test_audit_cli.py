"""Every command of ``python -m gyrolab`` — help, normal runs, errors — holds no reader-text defect."""

from strict import check
from surfaces import cli_surface


def test_the_command_line_as_a_teacher_reads_it(tmp_path):
    check("cli", cli_surface(tmp_path))

"""gyrolab: the helper library of the gyroscopic sensing elements workbook.

All computation of the book lives here; the notebooks only call it.

Examples
--------
>>> import gyrolab
>>> gyrolab.get_task("1.1").variants[:3]
('mercury', 'venus', 'earth')
"""

from gyrolab.course.planets import all_planets, get_planet, gravitational_constant
from gyrolab.course.registry import all_tasks, get_task

__all__ = ["get_planet", "all_planets", "gravitational_constant", "get_task", "all_tasks"]
__version__ = "0.1.0"

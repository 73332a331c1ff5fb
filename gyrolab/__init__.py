"""gyrolab: the helper library of the gyroscopic sensing elements workbook.

All computation of the book lives here; the notebooks only call it.

Examples
--------
>>> import gyrolab
>>> gyrolab.get_task("1.1").variants[:3]
('mercury', 'venus', 'earth')
"""
from .planets import get_planet, all_planets, gravitational_constant
from .tasks import get_task, all_tasks

__all__ = ["get_planet", "all_planets", "gravitational_constant", "get_task", "all_tasks"]
__version__ = "0.1.0"

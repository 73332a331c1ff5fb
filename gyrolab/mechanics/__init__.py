"""The engines: rotations, rigid bodies on frame chains, equations of motion, the symbolic → numeric seam, models.

They know nothing of tasks, variants, printed answers or errata (an import-linter contract forbids it):

* :mod:`.rotations` — rotation sequences in the book's convention, DCMs two ways, angular velocities, exact
  trigonometric zero tests;
* :mod:`.points` — the main dynamic quantities of a body of point masses, numerically;
* :mod:`.kinematics` — a point moving in a rotating body, two methods;
* :mod:`.bodies` — dynamic quantities of rigid bodies on a chain of frames (K, Q, T, Π, Gilbert's T*, Π*);
* :mod:`.dimensions` — every term of an equation checked by the units system;
* :mod:`.lagrange` — Lagrange's and Gilbert's equations, the moment law in moving axes, the spin form;
* :mod:`.seam` — equations compiled once into a first-order system and integrated (scipy);
* :mod:`.models` — the practicum's instruments as ready-made systems, symbolic and compiled;
* :mod:`.measure` — frequency, amplitude, mean rate and drift read off a trajectory;
* :mod:`.strapdown` — a strapdown attitude algorithm: the attitude composed from angle increments.

May import: gyrolab.core (units, formula, derivation, cache, invariants — not task, check, errata, tables or printed).
"""

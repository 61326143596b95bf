"""The core: any cable robot, knowing no paper and no workflow. The robot model and its files
(``robots``, ``cables``), statics and tension distribution, wrench sets and margins,
stiffness and the worst disturbance (``elastic``), sag, clearance, tilt limits, and the tidy
tables and figures of a grid of poses. Its public face is :mod:`fastcdpr.core.api`, which
``import fastcdpr as fc`` re-exports."""

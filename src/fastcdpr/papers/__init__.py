"""The three papers as clients of the core, each a vertical slice: its mechanism as a robot
generator, its studies as calls of the core, its figures and its scorecard measures.

* ``ufm``: Wang, Zhang et al., "Dimensional optimization and anti-disturbance analysis of an
  upgraded feed mechanism in FAST".
* ``aas``: Yin, Jiang, Yao, "An approximately analytical solution method for the cable-driven
  parallel robot in FAST", Research in Astronomy and Astrophysics 21 (2021) 12.
* ``cdfp``: Duan, Liu, Shao, Yao, Zhang, Caro, "Anti-disturbance performance analysis and the
  innovative design of the FAST fine-tuning platform", Mechanism and Machine Theory 197 (2024)
  105645.

The slices do not import one another (import-linter's independence contract, pyproject.toml)."""

"""Bring a CASPR cable model over: write a small CASPR cables file and analyse it (a model with
its <Model>_bodies.xml beside it needs no mass: fc.load_robot("X_cables.xml") reads it)."""

import tempfile
from pathlib import Path

import fastcdpr as fc

CABLE = """<cable_ideal name="cable {i}" attachment_reference="joint">
  <properties><force_min>10</force_min><force_max>500</force_max></properties>
  <attachments>
    <attachment><link>0</link><location>{b}</location></attachment>
    <attachment><link>1</link><location>{a}</location></attachment>
  </attachments>
</cable_ideal>"""
frame = ["1 1 2", "-1 1 2", "-1 -1 2", "1 -1 2", "1 1 0", "-1 1 0", "-1 -1 0", "1 -1 0"]
# crossed: each frame corner pulls the neighbouring platform corner (the cables then resist torsion)
platform = ["-0.1 0.1 0.05", "-0.1 -0.1 0.05", "0.1 -0.1 0.05", "0.1 0.1 0.05",
            "0.1 -0.1 -0.05", "0.1 0.1 -0.05", "-0.1 0.1 -0.05", "-0.1 -0.1 -0.05"]
cables = "\n".join(CABLE.format(i=i + 1, b=b, a=a) for i, (b, a) in enumerate(zip(frame, platform)))
with tempfile.TemporaryDirectory() as tmp:
    path = Path(tmp) / "cube_cables.xml"
    path.write_text(f'<?xml version="1.0"?>\n<cables default_cable_set="s"><cable_set id="s">{cables}</cable_set></cables>\n')
    robot = fc.load_robot(path, mass_kg=2.0)  # no cube_bodies.xml beside it: the mass is given
pose = [0.1, 0.1, 0.9, 0.1, 0.05, 0.1]  # off the centre: the centred level pose of this symmetric robot is singular
print(robot.name, robot.m, "cables;", "tensions (N):", fc.tensions(robot, pose).tension.round(2))
print("FMI:", round(float(fc.margins(robot, pose).fmi), 2), "N")

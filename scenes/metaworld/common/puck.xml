<!-- The puck of reach, push and pick-place: a 4 cm cylinder, 0.75 kg, free on the table. -->
<mujocoinclude>
  <body name="obj" pos="0 .6 .02">
    <freejoint name="objjoint"/>
    <geom name="objGeom" type="cylinder" size=".02 .02" mass=".75" rgba=".85 .15 .1 1"
          condim="4" friction="1 .1 .002" solimp=".99 .99 .01" solref=".01 1"/>
  </body>
</mujocoinclude>

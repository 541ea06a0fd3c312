<drawingAnimations version="1">
 <drawingAnimation name="D" spritesheet="sheet">
  <drawing node="R1" name="d1" drwId="0">
   <drw name="a" frame="1" repeat="6" skinId="1"/>
   <drw name="b" frame="1" repeat="6" skinId="2"/>
   <drw name="a" frame="7" repeat="6"/>
  </drawing>
  <drawing node="RM" name="dm"><drw name="b" frame="1" repeat="12"/></drawing>
  <drawing node="R2" name="d2"><drw name="a" frame="1" repeat="12"/></drawing>
  <drawing node="R3" name="d3"><drw name="c" frame="1" repeat="12"/></drawing>
  <drawing node="IRM" name="dim"><drw name="a" frame="4" repeat="3"/></drawing>
  <drawing node="R4" name="d4"><drw name="b" frame="1.5" repeat="10.5"/></drawing>
 </drawingAnimation>
</drawingAnimations>

<stages version="1">
 <stage name="Mini" unitWidth="1" unitHeight="1" resolutionWidth="64" resolutionHeight="64">
  <play name="p" skeleton="S" animation="A" drawingAnimation="D" framerate="24" markerLength="12"/>
  <sound name="beep.wav" time="2"/>
  <anchor node="R1" play="p"/>
  <meta name="loop" value="true"/>
  <meta name="box" value="0,0,1,1" node="R2" play="p"/>
  <skin skinId="1" name="Blue"/>
  <skin skinId="2" name="Red"/>
  <group groupId="1" name="Body"/>
  <node groupId="1" skinId="1,2" name="R1" drwId="0"/>
 </stage>
 <props name="Props">
  <prop name="q" skeleton="S" animation="A" drawingAnimation="D"/>
 </props>
</stages>

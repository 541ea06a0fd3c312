<animations>
 <animation name="Idle_H	p">
  <attrlinks>
   <attrlink attr="rotation.anglez" node="Hopez" node="Hop_Arm_L-P" timedvalue="ATV-0D0E0000005A1D0F"/>
   <attrlink attr="position.x" node="Hop_Arm_L-P" timedvalue="ATV-0D0E0000005A1D10"/>
  on.anglez" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D1D"/>
   <attrlink attr="position.x" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D1E"/>
   <attrlink attr="position.y" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D1F"/>
   <attrlink attr="position.z" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D20"/>
   <attrlink attr="scale.x" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D21"/>
   <attrlink attr="scale.y" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D22"/>
   <attrlink attr="skew" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D23"/>
   <attrlink attr="pivot" node="Hop_Head-P" timedvalue="PIVOT-TV-Hop_Head-P"/></attrlinks>
  <timedvalues>
   <bezier name="ATV-0D0E0000005A1D01">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D02">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D03">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" conrtSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D04">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D05">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D58">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
  
   </bezier>
   <pivot name="PIVOT-TV-Hop_Shadow">
    <pt x="0" y="-200" z="0" start="1"/>
   </pivot>
  </timedvalues>
 </animation>
</animations>

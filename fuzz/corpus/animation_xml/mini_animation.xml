<animations version="1">
 <animation name="A">
  <attrlinks>
   <attrlink node="P" attr="position.x" timedvalue="bx"/>
   <attrlink node="P" attr="position.y" timedvalue="ly"/>
   <attrlink node="P" attr="position.z" value="0.5"/>
   <attrlink node="P" attr="rotation.anglez" value="10"/>
   <attrlink node="P" attr="scale.xy" value="1.5"/>
   <attrlink node="P" attr="skew" value="5"/>
   <attrlink node="P" attr="pivot" timedvalue="pv"/>
   <attrlink node="R1" attr="offset" timedvalue="cm"/>
   <attrlink node="R1" attr="velocity" timedvalue="vel"/>
   <attrlink node="R1" attr="opacity" value="50"/>
   <attrlink node="R2" attr="scale.x" value="2"/>
   <attrlink node="R2" attr="scale.y" timedvalue="ly"/>
   <attrlink node="B1" attr="rest.offset.x" value="0"/>
   <attrlink node="B1" attr="rest.offset.y" value="-4"/>
   <attrlink node="B1" attr="rest.length" value="4"/>
   <attrlink node="B1" attr="rest.rotation.anglez" value="90"/>
   <attrlink node="B1" attr="deform.offset.x" value="0"/>
   <attrlink node="B1" attr="deform.offset.y" value="-4"/>
   <attrlink node="B1" attr="deform.length" value="4"/>
   <attrlink node="B1" attr="deform.rotation.anglez" timedvalue="bend"/>
   <attrlink node="B2" attr="rest.length" value="4"/>
   <attrlink node="B2" attr="deform.length" timedvalue="ly"/>
   <attrlink node="B2" attr="deform.rotation.z" value="-20"/>
  </attrlinks>
  <timedvalues>
   <bezier name="bx">
    <pt x="1" y="0" lx="0" ly="0" rx="3" ry="5" constSeg="false"/>
    <pt x="6" y="20" lx="4" ly="20" rx="7" ry="20" constSeg="true"/>
    <pt x="12" y="0" lx="10" ly="0" rx="13" ry="0" constSeg="false"/>
   </bezier>
   <linear name="ly">
    <pt x="1" y="0"/>
    <pt x="12" y="-5"/>
   </linear>
   <pivot name="pv">
    <pt x="1" y="2" z="0" start="1"/>
    <pt x="3" y="4" z="0" start="5"/>
   </pivot>
   <catmull name="cm" scaleX="2" scaleY="3" scaleZ="1">
    <pt x="0" y="0" z="0" lockedInTime="1" tension="0" continuity="0" bias="0"/>
    <pt x="1" y="1" z="0" tension="0.5" continuity="-0.5" bias="0.25"/>
    <pt x="2" y="0" z="0.5" lockedInTime="12"/>
   </catmull>
   <linear name="vel">
    <pt x="1" y="0"/>
    <pt x="12" y="1"/>
   </linear>
   <bezier name="bend">
    <pt x="1" y="0" lx="1" ly="0" rx="4" ry="0"/>
    <pt x="12" y="30" lx="9" ly="30" rx="12" ry="30"/>
   </bezier>
  </timedvalues>
 </animation>
</animations>

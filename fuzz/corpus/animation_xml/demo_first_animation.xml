<animations>
 <animation name="Idle_Hop">
  <attrlinks>
   <attrlink attr="rotation.anglez" node="Hop_MASTER" timedvalue="ATV-0D0E0000005A1D01"/>
   <attrlink attr="position.x" node="Hop_MASTER" timedvalue="ATV-0D0E0000005A1D02"/>
   <attrlink attr="position.y" node="Hop_MASTER" timedvalue="ATV-0D0E0000005A1D03"/>
   <attrlink attr="position.z" node="Hop_MASTER" timedvalue="ATV-0D0E0000005A1D04"/>
   <attrlink attr="scale.x" node="Hop_MASTER" timedvalue="ATV-0D0E0000005A1D05"/>
   <attrlink attr="scale.y" node="Hop_MASTER" timedvalue="ATV-0D0E0000005A1D06"/>
   <attrlink attr="skew" node="Hop_MASTER" timedvalue="ATV-0D0E0000005A1D07"/>
   <attrlink attr="pivot" node="Hop_MASTER" timedvalue="PIVOT-TV-Hop_MASTER"/>
   <attrlink attr="rotation.anglez" node="Hop_Body-P" timedvalue="ATV-0D0E0000005A1D08"/>
   <attrlink attr="position.x" node="Hop_Body-P" timedvalue="ATV-0D0E0000005A1D09"/>
   <attrlink attr="position.y" node="Hop_Body-P" timedvalue="ATV-0D0E0000005A1D0A"/>
   <attrlink attr="position.z" node="Hop_Body-P" timedvalue="ATV-0D0E0000005A1D0B"/>
   <attrlink attr="scale.x" node="Hop_Body-P" timedvalue="ATV-0D0E0000005A1D0C"/>
   <attrlink attr="scale.y" node="Hop_Body-P" timedvalue="ATV-0D0E0000005A1D0D"/>
   <attrlink attr="skew" node="Hop_Body-P" timedvalue="ATV-0D0E0000005A1D0E"/>
   <attrlink attr="pivot" node="Hop_Body-P" timedvalue="PIVOT-TV-Hop_Body-P"/>
   <attrlink attr="rotation.anglez" node="Hop_Arm_L-P" timedvalue="ATV-0D0E0000005A1D0F"/>
   <attrlink attr="position.x" node="Hop_Arm_L-P" timedvalue="ATV-0D0E0000005A1D10"/>
   <attrlink attr="position.y" node="Hop_Arm_L-P" timedvalue="ATV-0D0E0000005A1D11"/>
   <attrlink attr="position.z" node="Hop_Arm_L-P" timedvalue="ATV-0D0E0000005A1D12"/>
   <attrlink attr="scale.x" node="Hop_Arm_L-P" timedvalue="ATV-0D0E0000005A1D13"/>
   <attrlink attr="scale.y" node="Hop_Arm_L-P" timedvalue="ATV-0D0E0000005A1D14"/>
   <attrlink attr="skew" node="Hop_Arm_L-P" timedvalue="ATV-0D0E0000005A1D15"/>
   <attrlink attr="pivot" node="Hop_Arm_L-P" timedvalue="PIVOT-TV-Hop_Arm_L-P"/>
   <attrlink attr="rotation.anglez" node="Hop_Hand_L-P" timedvalue="ATV-0D0E0000005A1D16"/>
   <attrlink attr="position.x" node="Hop_Hand_L-P" timedvalue="ATV-0D0E0000005A1D17"/>
   <attrlink attr="position.y" node="Hop_Hand_L-P" timedvalue="ATV-0D0E0000005A1D18"/>
   <attrlink attr="position.z" node="Hop_Hand_L-P" timedvalue="ATV-0D0E0000005A1D19"/>
   <attrlink attr="scale.x" node="Hop_Hand_L-P" timedvalue="ATV-0D0E0000005A1D1A"/>
   <attrlink attr="scale.y" node="Hop_Hand_L-P" timedvalue="ATV-0D0E0000005A1D1B"/>
   <attrlink attr="skew" node="Hop_Hand_L-P" timedvalue="ATV-0D0E0000005A1D1C"/>
   <attrlink attr="pivot" node="Hop_Hand_L-P" timedvalue="PIVOT-TV-Hop_Hand_L-P"/>
   <attrlink attr="rotation.anglez" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D1D"/>
   <attrlink attr="position.x" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D1E"/>
   <attrlink attr="position.y" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D1F"/>
   <attrlink attr="position.z" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D20"/>
   <attrlink attr="scale.x" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D21"/>
   <attrlink attr="scale.y" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D22"/>
   <attrlink attr="skew" node="Hop_Head-P" timedvalue="ATV-0D0E0000005A1D23"/>
   <attrlink attr="pivot" node="Hop_Head-P" timedvalue="PIVOT-TV-Hop_Head-P"/>
   <attrlink attr="rotation.anglez" node="Hop_Antenna-P" timedvalue="ATV-0D0E0000005A1D24"/>
   <attrlink attr="position.x" node="Hop_Antenna-P" timedvalue="ATV-0D0E0000005A1D25"/>
   <attrlink attr="position.y" node="Hop_Antenna-P" timedvalue="ATV-0D0E0000005A1D26"/>
   <attrlink attr="position.z" node="Hop_Antenna-P" timedvalue="ATV-0D0E0000005A1D27"/>
   <attrlink attr="scale.x" node="Hop_Antenna-P" timedvalue="ATV-0D0E0000005A1D28"/>
   <attrlink attr="scale.y" node="Hop_Antenna-P" timedvalue="ATV-0D0E0000005A1D29"/>
   <attrlink attr="skew" node="Hop_Antenna-P" timedvalue="ATV-0D0E0000005A1D2A"/>
   <attrlink attr="pivot" node="Hop_Antenna-P" timedvalue="PIVOT-TV-Hop_Antenna-P"/>
   <attrlink attr="rotation.anglez" node="Hop_Face-P" timedvalue="ATV-0D0E0000005A1D2B"/>
   <attrlink attr="position.x" node="Hop_Face-P" timedvalue="ATV-0D0E0000005A1D2C"/>
   <attrlink attr="position.y" node="Hop_Face-P" timedvalue="ATV-0D0E0000005A1D2D"/>
   <attrlink attr="position.z" node="Hop_Face-P" timedvalue="ATV-0D0E0000005A1D2E"/>
   <attrlink attr="scale.x" node="Hop_Face-P" timedvalue="ATV-0D0E0000005A1D2F"/>
   <attrlink attr="scale.y" node="Hop_Face-P" timedvalue="ATV-0D0E0000005A1D30"/>
   <attrlink attr="skew" node="Hop_Face-P" timedvalue="ATV-0D0E0000005A1D31"/>
   <attrlink attr="pivot" node="Hop_Face-P" timedvalue="PIVOT-TV-Hop_Face-P"/>
   <attrlink attr="rotation.anglez" node="Hop_Mouth_Mask-P" timedvalue="ATV-0D0E0000005A1D32"/>
   <attrlink attr="position.x" node="Hop_Mouth_Mask-P" timedvalue="ATV-0D0E0000005A1D33"/>
   <attrlink attr="position.y" node="Hop_Mouth_Mask-P" timedvalue="ATV-0D0E0000005A1D34"/>
   <attrlink attr="position.z" node="Hop_Mouth_Mask-P" timedvalue="ATV-0D0E0000005A1D35"/>
   <attrlink attr="scale.x" node="Hop_Mouth_Mask-P" timedvalue="ATV-0D0E0000005A1D36"/>
   <attrlink attr="scale.y" node="Hop_Mouth_Mask-P" timedvalue="ATV-0D0E0000005A1D37"/>
   <attrlink attr="skew" node="Hop_Mouth_Mask-P" timedvalue="ATV-0D0E0000005A1D38"/>
   <attrlink attr="pivot" node="Hop_Mouth_Mask-P" timedvalue="PIVOT-TV-Hop_Mouth_Mask-P"/>
   <attrlink attr="rotation.anglez" node="Hop_Belly_Pattern-P" timedvalue="ATV-0D0E0000005A1D39"/>
   <attrlink attr="position.x" node="Hop_Belly_Pattern-P" timedvalue="ATV-0D0E0000005A1D3A"/>
   <attrlink attr="position.y" node="Hop_Belly_Pattern-P" timedvalue="ATV-0D0E0000005A1D3B"/>
   <attrlink attr="position.z" node="Hop_Belly_Pattern-P" timedvalue="ATV-0D0E0000005A1D3C"/>
   <attrlink attr="scale.x" node="Hop_Belly_Pattern-P" timedvalue="ATV-0D0E0000005A1D3D"/>
   <attrlink attr="scale.y" node="Hop_Belly_Pattern-P" timedvalue="ATV-0D0E0000005A1D3E"/>
   <attrlink attr="skew" node="Hop_Belly_Pattern-P" timedvalue="ATV-0D0E0000005A1D3F"/>
   <attrlink attr="pivot" node="Hop_Belly_Pattern-P" timedvalue="PIVOT-TV-Hop_Belly_Pattern-P"/>
   <attrlink attr="rotation.anglez" node="Hop_Arm_R-P" timedvalue="ATV-0D0E0000005A1D40"/>
   <attrlink attr="position.x" node="Hop_Arm_R-P" timedvalue="ATV-0D0E0000005A1D41"/>
   <attrlink attr="position.y" node="Hop_Arm_R-P" timedvalue="ATV-0D0E0000005A1D42"/>
   <attrlink attr="position.z" node="Hop_Arm_R-P" timedvalue="ATV-0D0E0000005A1D43"/>
   <attrlink attr="scale.x" node="Hop_Arm_R-P" timedvalue="ATV-0D0E0000005A1D44"/>
   <attrlink attr="scale.y" node="Hop_Arm_R-P" timedvalue="ATV-0D0E0000005A1D45"/>
   <attrlink attr="skew" node="Hop_Arm_R-P" timedvalue="ATV-0D0E0000005A1D46"/>
   <attrlink attr="pivot" node="Hop_Arm_R-P" timedvalue="PIVOT-TV-Hop_Arm_R-P"/>
   <attrlink attr="rotation.anglez" node="Hop_Hand_R-P" timedvalue="ATV-0D0E0000005A1D47"/>
   <attrlink attr="position.x" node="Hop_Hand_R-P" timedvalue="ATV-0D0E0000005A1D48"/>
   <attrlink attr="position.y" node="Hop_Hand_R-P" timedvalue="ATV-0D0E0000005A1D49"/>
   <attrlink attr="position.z" node="Hop_Hand_R-P" timedvalue="ATV-0D0E0000005A1D4A"/>
   <attrlink attr="scale.x" node="Hop_Hand_R-P" timedvalue="ATV-0D0E0000005A1D4B"/>
   <attrlink attr="scale.y" node="Hop_Hand_R-P" timedvalue="ATV-0D0E0000005A1D4C"/>
   <attrlink attr="skew" node="Hop_Hand_R-P" timedvalue="ATV-0D0E0000005A1D4D"/>
   <attrlink attr="pivot" node="Hop_Hand_R-P" timedvalue="PIVOT-TV-Hop_Hand_R-P"/>
   <attrlink attr="rotation.anglez" node="Hop_Leg_L-P" timedvalue="ATV-0D0E0000005A1D4E"/>
   <attrlink attr="position.x" node="Hop_Leg_L-P" timedvalue="ATV-0D0E0000005A1D4F"/>
   <attrlink attr="position.y" node="Hop_Leg_L-P" timedvalue="ATV-0D0E0000005A1D50"/>
   <attrlink attr="position.z" node="Hop_Leg_L-P" timedvalue="ATV-0D0E0000005A1D51"/>
   <attrlink attr="scale.x" node="Hop_Leg_L-P" timedvalue="ATV-0D0E0000005A1D52"/>
   <attrlink attr="scale.y" node="Hop_Leg_L-P" timedvalue="ATV-0D0E0000005A1D53"/>
   <attrlink attr="skew" node="Hop_Leg_L-P" timedvalue="ATV-0D0E0000005A1D54"/>
   <attrlink attr="pivot" node="Hop_Leg_L-P" timedvalue="PIVOT-TV-Hop_Leg_L-P"/>
   <attrlink attr="rotation.anglez" node="Hop_Leg_R-P" timedvalue="ATV-0D0E0000005A1D55"/>
   <attrlink attr="position.x" node="Hop_Leg_R-P" timedvalue="ATV-0D0E0000005A1D56"/>
   <attrlink attr="position.y" node="Hop_Leg_R-P" timedvalue="ATV-0D0E0000005A1D57"/>
   <attrlink attr="position.z" node="Hop_Leg_R-P" timedvalue="ATV-0D0E0000005A1D58"/>
   <attrlink attr="scale.x" node="Hop_Leg_R-P" timedvalue="ATV-0D0E0000005A1D59"/>
   <attrlink attr="scale.y" node="Hop_Leg_R-P" timedvalue="ATV-0D0E0000005A1D5A"/>
   <attrlink attr="skew" node="Hop_Leg_R-P" timedvalue="ATV-0D0E0000005A1D5B"/>
   <attrlink attr="pivot" node="Hop_Leg_R-P" timedvalue="PIVOT-TV-Hop_Leg_R-P"/>
   <attrlink attr="deform.offset.x" node="Hop_Antenna_Bone" timedvalue="DEFORM-OFFSET-X-Hop_Antenna_Bone"/>
   <attrlink attr="deform.offset.y" node="Hop_Antenna_Bone" timedvalue="DEFORM-OFFSET-Y-Hop_Antenna_Bone"/>
   <attrlink attr="deform.length" node="Hop_Antenna_Bone" timedvalue="DEFORM-LENGTH-Hop_Antenna_Bone"/>
   <attrlink attr="deform.rotation.z" node="Hop_Antenna_Bone" timedvalue="DEFORM-ROTATION-Hop_Antenna_Bone"/>
   <attrlink attr="rest.offset.x" node="Hop_Antenna_Bone" value="0"/>
   <attrlink attr="rest.offset.y" node="Hop_Antenna_Bone" value="150"/>
   <attrlink attr="rest.length" node="Hop_Antenna_Bone" value="18"/>
   <attrlink attr="rest.rotation.z" node="Hop_Antenna_Bone" value="1.5707963267948966"/>
   <attrlink attr="deform.offset.x" node="Hop_Antenna_Bone_1" timedvalue="DEFORM-OFFSET-X-Hop_Antenna_Bone_1"/>
   <attrlink attr="deform.offset.y" node="Hop_Antenna_Bone_1" timedvalue="DEFORM-OFFSET-Y-Hop_Antenna_Bone_1"/>
   <attrlink attr="deform.length" node="Hop_Antenna_Bone_1" timedvalue="DEFORM-LENGTH-Hop_Antenna_Bone_1"/>
   <attrlink attr="deform.rotation.z" node="Hop_Antenna_Bone_1" timedvalue="DEFORM-ROTATION-Hop_Antenna_Bone_1"/>
   <attrlink attr="rest.offset.x" node="Hop_Antenna_Bone_1" value="0"/>
   <attrlink attr="rest.offset.y" node="Hop_Antenna_Bone_1" value="0"/>
   <attrlink attr="rest.length" node="Hop_Antenna_Bone_1" value="18"/>
   <attrlink attr="rest.rotation.z" node="Hop_Antenna_Bone_1" value="0"/>
   <attrlink attr="deform.offset.x" node="Hop_Antenna_Bone_2" timedvalue="DEFORM-OFFSET-X-Hop_Antenna_Bone_2"/>
   <attrlink attr="deform.offset.y" node="Hop_Antenna_Bone_2" timedvalue="DEFORM-OFFSET-Y-Hop_Antenna_Bone_2"/>
   <attrlink attr="deform.length" node="Hop_Antenna_Bone_2" timedvalue="DEFORM-LENGTH-Hop_Antenna_Bone_2"/>
   <attrlink attr="deform.rotation.z" node="Hop_Antenna_Bone_2" timedvalue="DEFORM-ROTATION-Hop_Antenna_Bone_2"/>
   <attrlink attr="rest.offset.x" node="Hop_Antenna_Bone_2" value="0"/>
   <attrlink attr="rest.offset.y" node="Hop_Antenna_Bone_2" value="0"/>
   <attrlink attr="rest.length" node="Hop_Antenna_Bone_2" value="20"/>
   <attrlink attr="rest.rotation.z" node="Hop_Antenna_Bone_2" value="0"/>
   <attrlink attr="pivot" node="Hop_Hand_L" timedvalue="PIVOT-TV-Hop_Hand_L"/>
   <attrlink attr="opacity" node="Hop_Hand_L" value="1"/>
   <attrlink attr="pivot" node="Hop_Arm_L" timedvalue="PIVOT-TV-Hop_Arm_L"/>
   <attrlink attr="opacity" node="Hop_Arm_L" value="1"/>
   <attrlink attr="pivot" node="Hop_Antenna" timedvalue="PIVOT-TV-Hop_Antenna"/>
   <attrlink attr="opacity" node="Hop_Antenna" value="1"/>
   <attrlink attr="pivot" node="Hop_Eyes" timedvalue="PIVOT-TV-Hop_Eyes"/>
   <attrlink attr="opacity" node="Hop_Eyes" value="1"/>
   <attrlink attr="pivot" node="Hop_Mouth_Mask" timedvalue="PIVOT-TV-Hop_Mouth_Mask"/>
   <attrlink attr="opacity" node="Hop_Mouth_Mask" value="1"/>
   <attrlink attr="pivot" node="Hop_Mouth" timedvalue="PIVOT-TV-Hop_Mouth"/>
   <attrlink attr="opacity" node="Hop_Mouth" value="1"/>
   <attrlink attr="pivot" node="Hop_Face_Screen" timedvalue="PIVOT-TV-Hop_Face_Screen"/>
   <attrlink attr="opacity" node="Hop_Face_Screen" value="1"/>
   <attrlink attr="pivot" node="Hop_Head" timedvalue="PIVOT-TV-Hop_Head"/>
   <attrlink attr="opacity" node="Hop_Head" value="1"/>
   <attrlink attr="pivot" node="Hop_Ears" timedvalue="PIVOT-TV-Hop_Ears"/>
   <attrlink attr="opacity" node="Hop_Ears" value="1"/>
   <attrlink attr="pivot" node="Hop_Belly_Rim" timedvalue="PIVOT-TV-Hop_Belly_Rim"/>
   <attrlink attr="opacity" node="Hop_Belly_Rim" value="1"/>
   <attrlink attr="pivot" node="Hop_Belly_Window" timedvalue="PIVOT-TV-Hop_Belly_Window"/>
   <attrlink attr="opacity" node="Hop_Belly_Window" value="1"/>
   <attrlink attr="pivot" node="Hop_Belly_Screen" timedvalue="PIVOT-TV-Hop_Belly_Screen"/>
   <attrlink attr="opacity" node="Hop_Belly_Screen" value="1"/>
   <attrlink attr="pivot" node="Hop_Body" timedvalue="PIVOT-TV-Hop_Body"/>
   <attrlink attr="opacity" node="Hop_Body" value="1"/>
   <attrlink attr="pivot" node="Hop_Hand_R" timedvalue="PIVOT-TV-Hop_Hand_R"/>
   <attrlink attr="opacity" node="Hop_Hand_R" value="1"/>
   <attrlink attr="pivot" node="Hop_Arm_R" timedvalue="PIVOT-TV-Hop_Arm_R"/>
   <attrlink attr="opacity" node="Hop_Arm_R" value="1"/>
   <attrlink attr="pivot" node="Hop_Leg_L" timedvalue="PIVOT-TV-Hop_Leg_L"/>
   <attrlink attr="opacity" node="Hop_Leg_L" value="1"/>
   <attrlink attr="pivot" node="Hop_Leg_R" timedvalue="PIVOT-TV-Hop_Leg_R"/>
   <attrlink attr="opacity" node="Hop_Leg_R" value="1"/>
   <attrlink attr="pivot" node="Hop_Belly_Pattern" timedvalue="PIVOT-TV-Hop_Belly_Pattern"/>
   <attrlink attr="opacity" node="Hop_Belly_Pattern" value="0.9"/>
   <attrlink attr="scale.x" node="Hop_Shadow" timedvalue="ATV-0D0E0000005A1D5C"/>
   <attrlink attr="pivot" node="Hop_Shadow" timedvalue="PIVOT-TV-Hop_Shadow"/>
   <attrlink attr="opacity" node="Hop_Shadow" value="1"/>
  </attrlinks>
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
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D04">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D05">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D06">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D07">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_MASTER">
    <pt x="0" y="-200" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D08">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D09">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D0A">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D0B">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D0C">
    <pt x="1" y="1" rx="5" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="13" y="0.99" rx="17" ry="0.99" lx="9" ly="0.99" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="21" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D0D">
    <pt x="1" y="1" rx="5" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="13" y="1.03" rx="17" ry="1.03" lx="9" ly="1.03" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="21" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D0E">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Body-P">
    <pt x="0" y="-115" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D0F">
    <pt x="1" y="0.05" rx="5" ry="0.05" lx="1" ly="0.05" constSeg="false"/>
    <pt x="13" y="0.1" rx="17" ry="0.1" lx="9" ly="0.1" constSeg="false"/>
    <pt x="25" y="0.05" rx="25" ry="0.05" lx="21" ly="0.05" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D10">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D11">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D12">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D13">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D14">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D15">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Arm_L-P">
    <pt x="96" y="12" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D16">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D17">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D18">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D19">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D1A">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D1B">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D1C">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Hand_L-P">
    <pt x="100" y="-60" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D1D">
    <pt x="1" y="0" rx="3" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="7" y="0.04" rx="11" ry="0.04" lx="5" ly="0.04" constSeg="false"/>
    <pt x="19" y="-0.04" rx="21" ry="-0.04" lx="15" ly="-0.04" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="23" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D1E">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D1F">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D20">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D21">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D22">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D23">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Head-P">
    <pt x="0" y="30" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D24">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D25">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D26">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D27">
    <pt x="1" y="-1" rx="9" ry="-1" lx="1" ly="-1" constSeg="false"/>
    <pt x="25" y="-1" rx="25" ry="-1" lx="17" ly="-1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D28">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D29">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D2A">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Antenna-P">
    <pt x="0" y="150" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D2B">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D2C">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D2D">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D2E">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D2F">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D30">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D31">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Face-P">
    <pt x="0" y="88" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D32">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D33">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D34">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D35">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D36">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D37">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D38">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Mouth_Mask-P">
    <pt x="0" y="80" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D39">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <linear name="ATV-0D0E0000005A1D3A">
    <pt x="1" y="0"/>
    <pt x="25" y="-32"/>
   </linear>
   <bezier name="ATV-0D0E0000005A1D3B">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D3C">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D3D">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D3E">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D3F">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Belly_Pattern-P">
    <pt x="0" y="-48" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D40">
    <pt x="1" y="-0.05" rx="5" ry="-0.05" lx="1" ly="-0.05" constSeg="false"/>
    <pt x="13" y="-0.1" rx="17" ry="-0.1" lx="9" ly="-0.1" constSeg="false"/>
    <pt x="25" y="-0.05" rx="25" ry="-0.05" lx="21" ly="-0.05" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D41">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D42">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D43">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D44">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D45">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D46">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Arm_R-P">
    <pt x="-96" y="12" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D47">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D48">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D49">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D4A">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D4B">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D4C">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D4D">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Hand_R-P">
    <pt x="-100" y="-60" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D4E">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D4F">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D50">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D51">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D52">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D53">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D54">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Leg_L-P">
    <pt x="38" y="-105" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D55">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D56">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D57">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D58">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D59">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D5A">
    <pt x="1" y="1" rx="9" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="17" ly="1" constSeg="false"/>
   </bezier>
   <bezier name="ATV-0D0E0000005A1D5B">
    <pt x="1" y="0" rx="9" ry="0" lx="1" ly="0" constSeg="false"/>
    <pt x="25" y="0" rx="25" ry="0" lx="17" ly="0" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Leg_R-P">
    <pt x="-38" y="-105" z="0" start="1"/>
   </pivot>
   <linear name="DEFORM-OFFSET-X-Hop_Antenna_Bone">
    <pt x="1" y="0"/>
    <pt x="24" y="0"/>
   </linear>
   <linear name="DEFORM-OFFSET-Y-Hop_Antenna_Bone">
    <pt x="1" y="150"/>
    <pt x="24" y="150"/>
   </linear>
   <linear name="DEFORM-LENGTH-Hop_Antenna_Bone">
    <pt x="1" y="18"/>
    <pt x="24" y="18"/>
   </linear>
   <linear name="DEFORM-ROTATION-Hop_Antenna_Bone">
    <pt x="1" y="1.5707963268"/>
    <pt x="2" y="1.5966782313"/>
    <pt x="3" y="1.6207963268"/>
    <pt x="4" y="1.6415070049"/>
    <pt x="5" y="1.6573988672"/>
    <pt x="6" y="1.6673889094"/>
    <pt x="7" y="1.6707963268"/>
    <pt x="8" y="1.6673889094"/>
    <pt x="9" y="1.6573988672"/>
    <pt x="10" y="1.6415070049"/>
    <pt x="11" y="1.6207963268"/>
    <pt x="12" y="1.5966782313"/>
    <pt x="13" y="1.5707963268"/>
    <pt x="14" y="1.5449144223"/>
    <pt x="15" y="1.5207963268"/>
    <pt x="16" y="1.5000856487"/>
    <pt x="17" y="1.4841937864"/>
    <pt x="18" y="1.4742037442"/>
    <pt x="19" y="1.4707963268"/>
    <pt x="20" y="1.4742037442"/>
    <pt x="21" y="1.4841937864"/>
    <pt x="22" y="1.5000856487"/>
    <pt x="23" y="1.5207963268"/>
    <pt x="24" y="1.5449144223"/>
   </linear>
   <linear name="DEFORM-OFFSET-X-Hop_Antenna_Bone_1">
    <pt x="1" y="0"/>
    <pt x="24" y="0"/>
   </linear>
   <linear name="DEFORM-OFFSET-Y-Hop_Antenna_Bone_1">
    <pt x="1" y="0"/>
    <pt x="24" y="0"/>
   </linear>
   <linear name="DEFORM-LENGTH-Hop_Antenna_Bone_1">
    <pt x="1" y="18"/>
    <pt x="24" y="18"/>
   </linear>
   <linear name="DEFORM-ROTATION-Hop_Antenna_Bone_1">
    <pt x="1" y="-0.1004298527"/>
    <pt x="2" y="-0.0717628533"/>
    <pt x="3" y="-0.0382053341"/>
    <pt x="4" y="-0.0020441845"/>
    <pt x="5" y="0.0342562729"/>
    <pt x="6" y="0.068222222"/>
    <pt x="7" y="0.0975389393"/>
    <pt x="8" y="0.1202085391"/>
    <pt x="9" y="0.1346861257"/>
    <pt x="10" y="0.1399850753"/>
    <pt x="11" y="0.1357442734"/>
    <pt x="12" y="0.1222527236"/>
    <pt x="13" y="0.1004298527"/>
    <pt x="14" y="0.0717628533"/>
    <pt x="15" y="0.0382053341"/>
    <pt x="16" y="0.0020441845"/>
    <pt x="17" y="-0.0342562729"/>
    <pt x="18" y="-0.068222222"/>
    <pt x="19" y="-0.0975389393"/>
    <pt x="20" y="-0.1202085391"/>
    <pt x="21" y="-0.1346861257"/>
    <pt x="22" y="-0.1399850753"/>
    <pt x="23" y="-0.1357442734"/>
    <pt x="24" y="-0.1222527236"/>
   </linear>
   <linear name="DEFORM-OFFSET-X-Hop_Antenna_Bone_2">
    <pt x="1" y="0"/>
    <pt x="24" y="0"/>
   </linear>
   <linear name="DEFORM-OFFSET-Y-Hop_Antenna_Bone_2">
    <pt x="1" y="0"/>
    <pt x="24" y="0"/>
   </linear>
   <linear name="DEFORM-LENGTH-Hop_Antenna_Bone_2">
    <pt x="1" y="20"/>
    <pt x="24" y="20"/>
   </linear>
   <linear name="DEFORM-ROTATION-Hop_Antenna_Bone_2">
    <pt x="1" y="-0.1799232485"/>
    <pt x="2" y="-0.1751528432"/>
    <pt x="3" y="-0.158446061"/>
    <pt x="4" y="-0.1309414416"/>
    <pt x="5" y="-0.0945133793"/>
    <pt x="6" y="-0.0516443865"/>
    <pt x="7" y="-0.005255914"/>
    <pt x="8" y="0.0414907403"/>
    <pt x="9" y="0.0854098692"/>
    <pt x="10" y="0.1235084567"/>
    <pt x="11" y="0.153190147"/>
    <pt x="12" y="0.1724321819"/>
    <pt x="13" y="0.1799232485"/>
    <pt x="14" y="0.1751528432"/>
    <pt x="15" y="0.158446061"/>
    <pt x="16" y="0.1309414416"/>
    <pt x="17" y="0.0945133793"/>
    <pt x="18" y="0.0516443865"/>
    <pt x="19" y="0.005255914"/>
    <pt x="20" y="-0.0414907403"/>
    <pt x="21" y="-0.0854098692"/>
    <pt x="22" y="-0.1235084567"/>
    <pt x="23" y="-0.153190147"/>
    <pt x="24" y="-0.1724321819"/>
   </linear>
   <pivot name="PIVOT-TV-Hop_Hand_L">
    <pt x="100" y="-60" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Arm_L">
    <pt x="96" y="12" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Antenna">
    <pt x="0" y="150" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Eyes">
    <pt x="0" y="88" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Mouth_Mask">
    <pt x="0" y="80" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Mouth">
    <pt x="0" y="88" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Face_Screen">
    <pt x="0" y="88" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Head">
    <pt x="0" y="30" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Ears">
    <pt x="0" y="30" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Belly_Rim">
    <pt x="0" y="-48" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Belly_Window">
    <pt x="0" y="-48" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Belly_Screen">
    <pt x="0" y="-48" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Body">
    <pt x="0" y="-115" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Hand_R">
    <pt x="-100" y="-60" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Arm_R">
    <pt x="-96" y="12" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Leg_L">
    <pt x="38" y="-105" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Leg_R">
    <pt x="-38" y="-105" z="0" start="1"/>
   </pivot>
   <pivot name="PIVOT-TV-Hop_Belly_Pattern">
    <pt x="0" y="-48" z="0" start="1"/>
   </pivot>
   <bezier name="ATV-0D0E0000005A1D5C">
    <pt x="1" y="1" rx="5" ry="1" lx="1" ly="1" constSeg="false"/>
    <pt x="13" y="0.97" rx="17" ry="0.97" lx="9" ly="0.97" constSeg="false"/>
    <pt x="25" y="1" rx="25" ry="1" lx="21" ly="1" constSeg="false"/>
   </bezier>
   <pivot name="PIVOT-TV-Hop_Shadow">
    <pt x="0" y="-200" z="0" start="1"/>
   </pivot>
  </timedvalues>
 </animation>
</animations>

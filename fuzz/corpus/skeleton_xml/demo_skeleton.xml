<skeletons>
 <skeleton name="Hop">
  <nodes>
   <peg id="0" name="Hop_MASTER"/>
   <peg id="1" name="Hop_Body-P"/>
   <peg id="2" name="Hop_Arm_L-P"/>
   <peg id="3" name="Hop_Hand_L-P"/>
   <read id="4" name="Hop_Hand_L"/>
   <read id="5" name="Hop_Arm_L"/>
   <peg id="6" name="Hop_Head-P"/>
   <peg id="7" name="Hop_Antenna-P"/>
   <deform id="8" name="Hop_Antenna_Deformation"/>
   <deformRoot id="9" name="Hop_Antenna_Deformation-Root"/>
   <bone id="10" name="Hop_Antenna_Bone"/>
   <bone id="11" name="Hop_Antenna_Bone_1"/>
   <bone id="12" name="Hop_Antenna_Bone_2"/>
   <read id="13" name="Hop_Antenna"/>
   <peg id="14" name="Hop_Face-P"/>
   <read id="15" name="Hop_Eyes"/>
   <cutter id="16" name="Hop_Mouth_Cutter"/>
   <matte id="17" name="Hop_Mouth_Matte"/>
   <peg id="18" name="Hop_Mouth_Mask-P"/>
   <read id="19" name="Hop_Mouth_Mask"/>
   <read id="20" name="Hop_Mouth"/>
   <read id="21" name="Hop_Face_Screen"/>
   <read id="22" name="Hop_Head"/>
   <read id="23" name="Hop_Ears"/>
   <read id="24" name="Hop_Belly_Rim"/>
   <inverseCutter id="25" name="Hop_Belly_Cutter"/>
   <matte id="26" name="Hop_Belly_Matte"/>
   <read id="27" name="Hop_Belly_Window"/>
   <peg id="28" name="Hop_Belly_Pattern-P"/>
   <read id="29" name="Hop_Belly_Pattern"/>
   <read id="30" name="Hop_Belly_Screen"/>
   <read id="31" name="Hop_Body"/>
   <peg id="32" name="Hop_Arm_R-P"/>
   <peg id="33" name="Hop_Hand_R-P"/>
   <read id="34" name="Hop_Hand_R"/>
   <read id="35" name="Hop_Arm_R"/>
   <peg id="36" name="Hop_Leg_L-P"/>
   <read id="37" name="Hop_Leg_L"/>
   <peg id="38" name="Hop_Leg_R-P"/>
   <read id="39" name="Hop_Leg_R"/>
   <read id="40" name="Hop_Shadow"/>
  </nodes>
  <links>
   <link in="Hop" out="0"/>
   <link in="0" out="1"/>
   <link in="1" out="2"/>
   <link in="2" out="3"/>
   <link in="3" out="4"/>
   <link in="2" out="5"/>
   <link in="1" out="6"/>
   <link in="6" out="7"/>
   <link in="7" out="8"/>
   <link in="8" out="9"/>
   <link in="9" out="10"/>
   <link in="10" out="11"/>
   <link in="11" out="12"/>
   <link in="8" out="13"/>
   <link in="6" out="14"/>
   <link in="14" out="15"/>
   <link in="14" out="16"/>
   <link in="16" out="17"/>
   <link in="17" out="18"/>
   <link in="18" out="19"/>
   <link in="16" out="20"/>
   <link in="14" out="21"/>
   <link in="6" out="22"/>
   <link in="6" out="23"/>
   <link in="1" out="24"/>
   <link in="1" out="25"/>
   <link in="25" out="26"/>
   <link in="26" out="27"/>
   <link in="25" out="28"/>
   <link in="28" out="29"/>
   <link in="1" out="30"/>
   <link in="1" out="31"/>
   <link in="1" out="32"/>
   <link in="32" out="33"/>
   <link in="33" out="34"/>
   <link in="32" out="35"/>
   <link in="0" out="36"/>
   <link in="36" out="37"/>
   <link in="0" out="38"/>
   <link in="38" out="39"/>
   <link in="Hop" out="40"/>
  </links>
 </skeleton>
 <skeleton name="Hop_Balloon">
  <nodes>
   <peg id="41" name="Balloon-P"/>
   <read id="42" name="Balloon"/>
  </nodes>
  <links>
   <link in="Hop_Balloon" out="41"/>
   <link in="41" out="42"/>
  </links>
 </skeleton>
</skeletons>

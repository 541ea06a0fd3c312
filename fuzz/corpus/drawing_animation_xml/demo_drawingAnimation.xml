<drawingAnimations>
 <drawingAnimation spritesheet="demo" name="Idle_Hop">
  <drawing node="Hop_Hand_L" name="1-Hop_Hand_L">
   <drw frame="1" repeat="24" name="1-Hop_Hand_L-1.png"/>
  </drawing>
  <drawing node="Hop_Arm_L" name="2-Hop_Arm_L">
   <drw frame="1" repeat="24" name="2-Hop_Arm_L-1.png"/>
  </drawing>
  <drawing node="Hop_Antenna" name="3-Hop_Antenna">
   <drw frame="1" repeat="6" name="3-Hop_Antenna-1.png"/>
   <drw frame="7" repeat="6" name="3-Hop_Antenna-2.png"/>
   <drw frame="13" repeat="6" name="3-Hop_Antenna-1.png"/>
   <drw frame="19" repeat="6" name="3-Hop_Antenna-2.png"/>
  </drawing>
  <drawing node="Hop_Eyes" name="4-Hop_Eyes">
   <drw frame="1" repeat="15" name="4-Hop_Eyes-1.png"/>
   <drw frame="16" repeat="1" name="4-Hop_Eyes-2.png"/>
   <drw frame="17" repeat="2" name="4-Hop_Eyes-3.png"/>
   <drw frame="19" repeat="1" name="4-Hop_Eyes-2.png"/>
   <drw frame="20" repeat="5" name="4-Hop_Eyes-1.png"/>
  </drawing>
  <drawing node="Hop_Mouth_Mask" name="5-Hop_Mouth_Mask">
   <drw frame="1" repeat="24" name="5-Hop_Mouth_Mask-1.png"/>
  </drawing>
  <drawing node="Hop_Mouth" name="6-Hop_Mouth">
   <drw frame="1" repeat="24" name="6-Hop_Mouth-1.png"/>
  </drawing>
  <drawing node="Hop_Face_Screen" name="7-Hop_Face_Screen">
   <drw frame="1" repeat="24" name="7-Hop_Face_Screen-1.png"/>
  </drawing>
  <drawing node="Hop_Head" name="8-Hop_Head">
   <drw frame="1" repeat="24" name="8-Hop_Head-1.png"/>
  </drawing>
  <drawing node="Hop_Ears" name="9-Hop_Ears">
   <drw frame="1" repeat="24" name="9-Hop_Ears-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Rim" name="10-Hop_Belly_Rim">
   <drw frame="1" repeat="24" name="10-Hop_Belly_Rim-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Window" name="11-Hop_Belly_Window">
   <drw frame="1" repeat="24" name="11-Hop_Belly_Window-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Pattern" name="12-Hop_Belly_Pattern">
   <drw frame="1" repeat="24" name="12-Hop_Belly_Pattern-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Screen" name="13-Hop_Belly_Screen">
   <drw frame="1" repeat="24" name="13-Hop_Belly_Screen-1.png"/>
  </drawing>
  <drawing node="Hop_Body" name="14-Hop_Body">
   <drw frame="1" repeat="24" name="14-Hop_Body-1.png"/>
  </drawing>
  <drawing node="Hop_Hand_R" name="15-Hop_Hand_R">
   <drw frame="1" repeat="24" name="15-Hop_Hand_R-1.png"/>
  </drawing>
  <drawing node="Hop_Arm_R" name="16-Hop_Arm_R">
   <drw frame="1" repeat="24" name="16-Hop_Arm_R-1.png"/>
  </drawing>
  <drawing node="Hop_Leg_L" name="17-Hop_Leg_L">
   <drw frame="1" repeat="24" name="17-Hop_Leg_L-1.png"/>
  </drawing>
  <drawing node="Hop_Leg_R" name="18-Hop_Leg_R">
   <drw frame="1" repeat="24" name="18-Hop_Leg_R-1.png"/>
  </drawing>
  <drawing node="Hop_Shadow" name="19-Hop_Shadow">
   <drw frame="1" repeat="24" name="19-Hop_Shadow-1.png"/>
  </drawing>
 </drawingAnimation>
 <drawingAnimation spritesheet="demo" name="Walk_Hop">
  <drawing node="Hop_Hand_L" name="1-Hop_Hand_L">
   <drw frame="1" repeat="16" name="1-Hop_Hand_L-1.png"/>
  </drawing>
  <drawing node="Hop_Arm_L" name="2-Hop_Arm_L">
   <drw frame="1" repeat="16" name="2-Hop_Arm_L-1.png"/>
  </drawing>
  <drawing node="Hop_Antenna" name="3-Hop_Antenna">
   <drw frame="1" repeat="16" name="3-Hop_Antenna-1.png"/>
  </drawing>
  <drawing node="Hop_Eyes" name="4-Hop_Eyes">
   <drw frame="1" repeat="16" name="4-Hop_Eyes-1.png"/>
  </drawing>
  <drawing node="Hop_Mouth_Mask" name="5-Hop_Mouth_Mask">
   <drw frame="1" repeat="16" name="5-Hop_Mouth_Mask-1.png"/>
  </drawing>
  <drawing node="Hop_Mouth" name="6-Hop_Mouth">
   <drw frame="1" repeat="16" name="6-Hop_Mouth-1.png"/>
  </drawing>
  <drawing node="Hop_Face_Screen" name="7-Hop_Face_Screen">
   <drw frame="1" repeat="16" name="7-Hop_Face_Screen-1.png"/>
  </drawing>
  <drawing node="Hop_Head" name="8-Hop_Head">
   <drw frame="1" repeat="16" name="8-Hop_Head-1.png"/>
  </drawing>
  <drawing node="Hop_Ears" name="9-Hop_Ears">
   <drw frame="1" repeat="16" name="9-Hop_Ears-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Rim" name="10-Hop_Belly_Rim">
   <drw frame="1" repeat="16" name="10-Hop_Belly_Rim-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Window" name="11-Hop_Belly_Window">
   <drw frame="1" repeat="16" name="11-Hop_Belly_Window-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Pattern" name="12-Hop_Belly_Pattern">
   <drw frame="1" repeat="16" name="12-Hop_Belly_Pattern-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Screen" name="13-Hop_Belly_Screen">
   <drw frame="1" repeat="16" name="13-Hop_Belly_Screen-1.png"/>
  </drawing>
  <drawing node="Hop_Body" name="14-Hop_Body">
   <drw frame="1" repeat="16" name="14-Hop_Body-1.png"/>
  </drawing>
  <drawing node="Hop_Hand_R" name="15-Hop_Hand_R">
   <drw frame="1" repeat="16" name="15-Hop_Hand_R-1.png"/>
  </drawing>
  <drawing node="Hop_Arm_R" name="16-Hop_Arm_R">
   <drw frame="1" repeat="16" name="16-Hop_Arm_R-1.png"/>
  </drawing>
  <drawing node="Hop_Leg_L" name="17-Hop_Leg_L">
   <drw frame="1" repeat="16" name="17-Hop_Leg_L-1.png"/>
  </drawing>
  <drawing node="Hop_Leg_R" name="18-Hop_Leg_R">
   <drw frame="1" repeat="16" name="18-Hop_Leg_R-1.png"/>
  </drawing>
  <drawing node="Hop_Shadow" name="19-Hop_Shadow">
   <drw frame="1" repeat="16" name="19-Hop_Shadow-1.png"/>
  </drawing>
 </drawingAnimation>
 <drawingAnimation spritesheet="demo" name="Wave_Hop">
  <drawing node="Hop_Hand_L" name="1-Hop_Hand_L">
   <drw frame="1" repeat="2" name="1-Hop_Hand_L-1.png"/>
   <drw frame="3" repeat="18" name="1-Hop_Hand_L-2.png"/>
  </drawing>
  <drawing node="Hop_Arm_L" name="2-Hop_Arm_L">
   <drw frame="1" repeat="20" name="2-Hop_Arm_L-1.png"/>
  </drawing>
  <drawing node="Hop_Antenna" name="3-Hop_Antenna">
   <drw frame="1" repeat="5" name="3-Hop_Antenna-1.png"/>
   <drw frame="6" repeat="5" name="3-Hop_Antenna-2.png"/>
   <drw frame="11" repeat="5" name="3-Hop_Antenna-1.png"/>
   <drw frame="16" repeat="5" name="3-Hop_Antenna-2.png"/>
  </drawing>
  <drawing node="Hop_Eyes" name="4-Hop_Eyes">
   <drw frame="1" repeat="3" name="4-Hop_Eyes-1.png"/>
   <drw frame="4" repeat="17" name="4-Hop_Eyes-4.png"/>
  </drawing>
  <drawing node="Hop_Mouth_Mask" name="5-Hop_Mouth_Mask">
   <drw frame="1" repeat="20" name="5-Hop_Mouth_Mask-1.png"/>
  </drawing>
  <drawing node="Hop_Mouth" name="6-Hop_Mouth">
   <drw frame="1" repeat="20" name="6-Hop_Mouth-1.png"/>
  </drawing>
  <drawing node="Hop_Face_Screen" name="7-Hop_Face_Screen">
   <drw frame="1" repeat="20" name="7-Hop_Face_Screen-1.png"/>
  </drawing>
  <drawing node="Hop_Head" name="8-Hop_Head">
   <drw frame="1" repeat="20" name="8-Hop_Head-1.png"/>
  </drawing>
  <drawing node="Hop_Ears" name="9-Hop_Ears">
   <drw frame="1" repeat="20" name="9-Hop_Ears-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Rim" name="10-Hop_Belly_Rim">
   <drw frame="1" repeat="20" name="10-Hop_Belly_Rim-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Window" name="11-Hop_Belly_Window">
   <drw frame="1" repeat="20" name="11-Hop_Belly_Window-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Pattern" name="12-Hop_Belly_Pattern">
   <drw frame="1" repeat="20" name="12-Hop_Belly_Pattern-1.png"/>
  </drawing>
  <drawing node="Hop_Belly_Screen" name="13-Hop_Belly_Screen">
   <drw frame="1" repeat="20" name="13-Hop_Belly_Screen-1.png"/>
  </drawing>
  <drawing node="Hop_Body" name="14-Hop_Body">
   <drw frame="1" repeat="20" name="14-Hop_Body-1.png"/>
  </drawing>
  <drawing node="Hop_Hand_R" name="15-Hop_Hand_R">
   <drw frame="1" repeat="20" name="15-Hop_Hand_R-1.png"/>
  </drawing>
  <drawing node="Hop_Arm_R" name="16-Hop_Arm_R">
   <drw frame="1" repeat="20" name="16-Hop_Arm_R-1.png"/>
  </drawing>
  <drawing node="Hop_Leg_L" name="17-Hop_Leg_L">
   <drw frame="1" repeat="20" name="17-Hop_Leg_L-1.png"/>
  </drawing>
  <drawing node="Hop_Leg_R" name="18-Hop_Leg_R">
   <drw frame="1" repeat="20" name="18-Hop_Leg_R-1.png"/>
  </drawing>
  <drawing node="Hop_Shadow" name="19-Hop_Shadow">
   <drw frame="1" repeat="20" name="19-Hop_Shadow-1.png"/>
  </drawing>
 </drawingAnimation>
 <drawingAnimation spritesheet="demo" name="Float_Balloon">
  <drawing node="Balloon" name="20-Balloon">
   <drw frame="1" repeat="24" name="20-Balloon-1.png"/>
  </drawing>
 </drawingAnimation>
</drawingAnimations>

<!DOCTYPE spritesheets>
<spritesheets>
 <spritesheet resolution="hd" width="1024" height="512" name="demo" filename="spriteSheets/demo-hd.png">
  <sprite scaleY="1" angleDegrees="0" rect="240,184,64,52" offsetX="96" offsetY="-78" name="1-Hop_Hand_L-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="124,184,72,76" offsetX="96" offsetY="-90" name="1-Hop_Hand_L-2.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="948,0,48,116" offsetX="96" offsetY="-22" name="2-Hop_Arm_L-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="728,136,56,108" offsetX="0" offsetY="178" name="3-Hop_Antenna-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="788,136,40,100" offsetX="0" offsetY="174" name="3-Hop_Antenna-2.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="124,264,112,60" offsetX="0" offsetY="98" name="4-Hop_Eyes-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="648,316,112,40" offsetX="0" offsetY="92" name="4-Hop_Eyes-2.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="764,316,120,32" offsetX="0" offsetY="92" name="4-Hop_Eyes-3.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="240,292,120,44" offsetX="0" offsetY="98" name="4-Hop_Eyes-4.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="948,292,72,40" offsetX="0" offsetY="80" name="5-Hop_Mouth_Mask-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="240,240,64,48" offsetX="0" offsetY="68" name="6-Hop_Mouth-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="508,160,168,104" offsetX="0" offsetY="88" name="7-Hop_Face_Screen-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="508,0,216,156" offsetX="0" offsetY="98" name="8-Hop_Head-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="680,248,264,64" offsetX="0" offsetY="92" name="9-Hop_Ears-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="896,120,112,112" offsetX="0" offsetY="-48" name="10-Hop_Belly_Rim-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="412,180,88,88" offsetX="0" offsetY="-48" name="11-Hop_Belly_Window-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="124,0,184,180" offsetX="0" offsetY="-50" name="12-Hop_Belly_Pattern-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="312,180,96,96" offsetX="0" offsetY="-48" name="13-Hop_Belly_Screen-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="312,0,192,176" offsetX="0" offsetY="-40" name="14-Hop_Body-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="948,236,64,52" offsetX="-96" offsetY="-78" name="15-Hop_Hand_R-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="896,0,48,116" offsetX="-96" offsetY="-22" name="16-Hop_Arm_R-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="728,0,80,132" offsetX="44" offsetY="-142" name="17-Hop_Leg_L-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="812,0,80,132" offsetX="-44" offsetY="-142" name="18-Hop_Leg_R-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="412,272,232,56" offsetX="0" offsetY="-200" name="19-Hop_Shadow-1.png" scaleX="1"/>
  <sprite scaleY="1" angleDegrees="0" rect="0,0,120,340" offsetX="-152" offsetY="86" name="20-Balloon-1.png" scaleX="1"/>
 </spritesheet>
 <spritesheet resolution="sd" width="512" height="256" name="demo" filename="spriteSheets/demo-sd.png">
  <sprite scaleY="2" angleDegrees="0" rect="120,92,32,26" offsetX="48" offsetY="-39" name="1-Hop_Hand_L-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="62,92,36,38" offsetX="48" offsetY="-45" name="1-Hop_Hand_L-2.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="474,0,24,58" offsetX="48" offsetY="-11" name="2-Hop_Arm_L-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="364,68,28,54" offsetX="0" offsetY="89" name="3-Hop_Antenna-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="394,68,20,50" offsetX="0" offsetY="87" name="3-Hop_Antenna-2.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="62,132,56,30" offsetX="0" offsetY="49" name="4-Hop_Eyes-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="324,158,56,20" offsetX="0" offsetY="46" name="4-Hop_Eyes-2.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="382,158,60,16" offsetX="0" offsetY="46" name="4-Hop_Eyes-3.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="120,146,60,22" offsetX="0" offsetY="49" name="4-Hop_Eyes-4.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="474,146,36,20" offsetX="0" offsetY="40" name="5-Hop_Mouth_Mask-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="120,120,32,24" offsetX="0" offsetY="34" name="6-Hop_Mouth-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="254,80,84,52" offsetX="0" offsetY="44" name="7-Hop_Face_Screen-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="254,0,108,78" offsetX="0" offsetY="49" name="8-Hop_Head-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="340,124,132,32" offsetX="0" offsetY="46" name="9-Hop_Ears-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="448,60,56,56" offsetX="0" offsetY="-24" name="10-Hop_Belly_Rim-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="206,90,44,44" offsetX="0" offsetY="-24" name="11-Hop_Belly_Window-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="62,0,92,90" offsetX="0" offsetY="-25" name="12-Hop_Belly_Pattern-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="156,90,48,48" offsetX="0" offsetY="-24" name="13-Hop_Belly_Screen-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="156,0,96,88" offsetX="0" offsetY="-20" name="14-Hop_Body-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="474,118,32,26" offsetX="-48" offsetY="-39" name="15-Hop_Hand_R-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="448,0,24,58" offsetX="-48" offsetY="-11" name="16-Hop_Arm_R-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="364,0,40,66" offsetX="22" offsetY="-71" name="17-Hop_Leg_L-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="406,0,40,66" offsetX="-22" offsetY="-71" name="18-Hop_Leg_R-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="206,136,116,28" offsetX="0" offsetY="-100" name="19-Hop_Shadow-1.png" scaleX="2"/>
  <sprite scaleY="2" angleDegrees="0" rect="0,0,60,170" offsetX="-76" offsetY="43" name="20-Balloon-1.png" scaleX="2"/>
 </spritesheet>
</spritesheets>

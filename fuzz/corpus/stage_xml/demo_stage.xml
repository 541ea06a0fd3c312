<stages>
 <stage name="Hop_Idle">
  <play drawingAnimation="Idle_Hop" name="play_Hop" skeleton="Hop" animation="Idle_Hop"/>
  <anchor node="Hop_Hand_R" play="play_Hop"/>
  <meta name="loop" value="true"/>
  <meta name="hitbox" value="-120,-200,120,220" node="Hop_Body"/>
 </stage>
 <stage name="Hop_Walk">
  <play drawingAnimation="Walk_Hop" name="play_Hop" skeleton="Hop" animation="Walk_Hop"/>
  <anchor node="Hop_Hand_R" play="play_Hop"/>
  <sound name="hop.wav" time="5"/>
  <meta name="loop" value="true"/>
  <meta name="footstep" value="1,9" node="Hop_Leg_L" play="play_Hop"/>
 </stage>
 <stage name="Hop_Wave">
  <play drawingAnimation="Wave_Hop" name="play_Hop" skeleton="Hop" animation="Wave_Hop"/>
  <anchor node="Hop_Hand_R" play="play_Hop"/>
  <meta name="loop" value="false"/>
  <meta name="greeting" value="Hi!" node="Hop_Hand_L"/>
 </stage>
 <props name="Hop_Props">
  <prop drawingAnimation="Float_Balloon" name="Hop_Balloon" skeleton="Hop_Balloon" animation="Float_Balloon"/>
 </props>
</stages>

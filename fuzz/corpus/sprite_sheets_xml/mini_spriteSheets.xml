<spritesheets>
 <spritesheet name="sheet" resolution="hd" filename="sheet-hd.png" width="16" height="16">
  <sprite name="a" rect="0,0,8,8" offsetX="1" offsetY="-1" scaleX="1" scaleY="1" angleDegrees="0"/>
  <sprite name="b" rect="8,0,8,8" offsetX="0" offsetY="0" scaleX="1" scaleY="1" angleDegrees="30"/>
  <sprite name="c" rect="0,8,16,8" offsetX="0" offsetY="2" scaleX="1" scaleY="1" angleDegrees="0"/>
 </spritesheet>
 <spritesheet name="sheet" resolution="sd" filename="sheet-sd.png">
  <sprite name="a" rect="0,0,4,4" scaleX="2" scaleY="2"/>
  <sprite name="b" rect="4,0,4,4" scaleX="2" scaleY="2"/>
  <sprite name="c" rect="0,4,8,4" scaleX="2" scaleY="2"/>
 </spritesheet>
</spritesheets>

<skeletons version="1" tgspath="mini.tgs">
 <skeleton name="S">
  <nodes>
   <peg id="0" name="P"/>
   <read id="1" name="R1" visible="true"/>
   <cutter id="2" name="C"/>
   <matte id="3" name="M"/>
   <read id="4" name="RM"/>
   <read id="5" name="R2"/>
   <deform id="6" name="Def"/>
   <deformRoot id="7" name="DefRoot"/>
   <bone id="8" name="B1"/>
   <bone id="9" name="B2"/>
   <read id="10" name="R3"/>
   <inverseCutter id="11" name="IC"/>
   <matte id="12" name="IM"/>
   <read id="13" name="IRM"/>
   <read id="14" name="R4"/>
  </nodes>
  <links>
   <link in="S" out="0"/>
   <link in="0" out="1"/>
   <link in="0" out="2"/>
   <link in="2" out="3" port="1"/>
   <link in="3" out="4"/>
   <link in="2" out="5"/>
   <link in="0" out="6"/>
   <link in="6" out="7"/>
   <link in="7" out="8"/>
   <link in="8" out="9"/>
   <link in="6" out="10"/>
   <link in="0" out="11"/>
   <link in="11" out="12"/>
   <link in="12" out="13"/>
   <link in="11" out="14"/>
  </links>
 </skeleton>
</skeletons>

<?xml version="1.0" encoding="UTF-8"?>
<!-- The over-inflation block: how far each stage of one canopy overshoots its drag area and
     how fast it returns (NASA CPAS practice; the paper's law has none). A model whose canopy
     may overshoot includes it next to the canopy block with the same prefix
     (<Include block="Overshoot" prefix="..."/>); Parachute.fmu, the paper's model, does not.
     C_x = 1 (the start values) is the paper's law bit for bit. -->
<Block name="Overshoot">
  <ModelVariables>
    <ScalarVariable name="Cx" causality="parameter" variability="fixed" initial="exact" description="Over-inflation factor of the full canopy (&gt;= 1): its drag area grows by Eq. 3 to $Cx times (CDA)0 at its fill end and returns to (CDA)0 in a straight line over $t_x; 1 = none (the paper's law)">
      <Real unit="1" start="1" min="1" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="t_x" causality="parameter" variability="fixed" initial="exact" description="Time over which the full canopy returns from $Cx times (CDA)0 to (CDA)0 (&gt;= 0; &gt; 0 where $Cx &gt; 1)">
      <Real unit="s" start="0" min="0" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="reef_Cx_1" causality="parameter" variability="fixed" initial="exact" description="Over-inflation factor of reefed stage 1 (&gt;= 1): its drag area grows by Eq. 3 to $reef_Cx_1 times its target at its fill end and returns to the target in a straight line over $reef_t_x_1; 1 = none (the paper's law); used when reef_stages &gt;= 1">
      <Real unit="1" start="1" min="1" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="reef_t_x_1" causality="parameter" variability="fixed" initial="exact" description="Time over which reefed stage 1 returns from $reef_Cx_1 times its target to the target (&gt;= 0; &gt; 0 where $reef_Cx_1 &gt; 1); a cut during the return starts the next stage from the area at the cut">
      <Real unit="s" start="0" min="0" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="reef_Cx_2" causality="parameter" variability="fixed" initial="exact" description="Over-inflation factor of reefed stage 2 (&gt;= 1): its drag area grows by Eq. 3 to $reef_Cx_2 times its target at its fill end and returns to the target in a straight line over $reef_t_x_2; 1 = none (the paper's law); used when reef_stages &gt;= 2">
      <Real unit="1" start="1" min="1" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="reef_t_x_2" causality="parameter" variability="fixed" initial="exact" description="Time over which reefed stage 2 returns from $reef_Cx_2 times its target to the target (&gt;= 0; &gt; 0 where $reef_Cx_2 &gt; 1); a cut during the return starts the next stage from the area at the cut">
      <Real unit="s" start="0" min="0" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="reef_Cx_3" causality="parameter" variability="fixed" initial="exact" description="Over-inflation factor of reefed stage 3 (&gt;= 1): its drag area grows by Eq. 3 to $reef_Cx_3 times its target at its fill end and returns to the target in a straight line over $reef_t_x_3; 1 = none (the paper's law); used when reef_stages &gt;= 3">
      <Real unit="1" start="1" min="1" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="reef_t_x_3" causality="parameter" variability="fixed" initial="exact" description="Time over which reefed stage 3 returns from $reef_Cx_3 times its target to the target (&gt;= 0; &gt; 0 where $reef_Cx_3 &gt; 1); a cut during the return starts the next stage from the area at the cut">
      <Real unit="s" start="0" min="0" max="1e5"/>
    </ScalarVariable>
  </ModelVariables>
</Block>

<?xml version="1.0" encoding="UTF-8"?>
<!-- The canopy block: the variables of one canopy (Table 1's type, its sizing, its reefed stages
     and their peaks), declared once for every model that has a canopy. A model includes it in
     its ModelVariables with <Include block="Canopy" prefix="..."/>, once per canopy; the
     generator (fmi-layer's generate::assemble) puts the variables there with the prefix on
     every name and on every $name in a description, numbers them with the model's own, and
     adds the Canopy type to the model's TypeDefinitions. What depends on the model (its
     ModelStructure entries, and m, g, rho, t_f, F_D, CDA, F_max, t_O) is the model's own.
     The units used here must be among the model's UnitDefinitions; build.rs checks the
     Canopy items against data/canopies.csv. -->
<Block name="Canopy">
  <TypeDefinitions>
    <SimpleType name="Canopy" description="Canopy type of Table 1 (values are Table 1's numbers)">
      <Enumeration>
        <Item name="FlatRibbon" value="1" description="Flat ribbon: CD0 0.45-0.50, n 14, beta 1"/>
        <Item name="ConicalRibbon" value="2" description="Conical ribbon: CD0 0.50-0.55, n 14, beta 1"/>
        <Item name="Ribbon" value="3" description="Ribbon: CD0 0.30-0.46, n 14, beta 1"/>
        <Item name="Ringslot" value="4" description="Ringslot: CD0 0.56-0.65, n 14, beta 1"/>
        <Item name="Ringsail" value="5" description="Ringsail: CD0 0.75-0.85, n 7, beta 1"/>
        <Item name="DiscGapBand" value="6" description="Disc-gap-band: CD0 0.52-0.58, n 10, beta 1"/>
        <Item name="Cross" value="7" description="Cross: CD0 0.60-0.85, n 11.7, beta 1"/>
        <Item name="FlatCircular" value="8" description="Flat circular: CD0 0.75-0.80, n 8, beta 2"/>
        <Item name="Conical" value="9" description="Conical: CD0 0.75-0.90, n 8, beta 2"/>
        <Item name="Biconical" value="10" description="Biconical: CD0 0.75-0.92, n 8, beta 2"/>
        <Item name="Triconical" value="11" description="Triconical: CD0 0.80-0.96, n 8, beta 2"/>
        <Item name="ExtendedSkirt10" value="12" description="Extended skirt 10%: CD0 0.78-0.87, n 10, beta 2"/>
        <Item name="ExtendedSkirt14_3" value="13" description="Extended skirt 14.3%: CD0 0.75-0.90, n 12, beta 2"/>
        <Item name="Hemispherical" value="14" description="Hemispherical: CD0 0.62-0.77, n 8, beta 2"/>
        <Item name="GuideSurface" value="15" description="Guide surface: CD0 0.28-0.42, n 5, beta 2"/>
        <Item name="Annular" value="16" description="Annular: CD0 0.85-0.95, n 9, beta 2"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <ModelVariables>
    <ScalarVariable name="canopy" causality="parameter" variability="fixed" initial="exact" description="Canopy type (Table 1): gives CD0 (middle of its range), n and beta unless $use_CD0, $use_n or $use_beta override them">
      <Enumeration declaredType="Canopy" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="canopy_no" causality="parameter" variability="fixed" initial="exact" description="Canopy type as a plain Integer (Table 1 row 1..16), for importers that do not show Enumerations (Ecos, libcosim): when not 0 it overrides $canopy; 0 = use $canopy">
      <Integer start="0" min="0" max="16"/>
    </ScalarVariable>
    <ScalarVariable name="V_s" causality="parameter" variability="fixed" initial="exact" description="Design steady descent velocity V_s (> 0): sizes D0 by Eq. 8 unless $use_D0 is true">
      <Real unit="m/s" start="10" min="1e-2" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="use_D0" causality="parameter" variability="fixed" initial="exact" description="true: the nominal diameter is $D0_user; false: D0 is sized by Eq. 8 from m, g, the sizing density, CD0 and $V_s">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="D0_user" causality="parameter" variability="fixed" initial="exact" description="Nominal diameter D0 given by the user (> 0); used only when $use_D0 is true">
      <Real unit="m" start="10" min="1e-3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="use_CD0" causality="parameter" variability="fixed" initial="exact" description="true: the drag coefficient is $CD0_user; false: the middle of the canopy's Table 1 range">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="CD0_user" causality="parameter" variability="fixed" initial="exact" description="Drag coefficient CD0 given by the user (> 0); used only when $use_CD0 is true">
      <Real unit="1" start="0.8" min="1e-3" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="use_n" causality="parameter" variability="fixed" initial="exact" description="true: the filling parameter is $n_user; false: the canopy's Table 1 value">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="n_user" causality="parameter" variability="fixed" initial="exact" description="Filling parameter n given by the user (> 0, Eq. 2); used only when $use_n is true">
      <Real unit="1" start="8" min="1e-2" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="use_beta" causality="parameter" variability="fixed" initial="exact" description="true: the inflation exponent is $beta_user (e.g. 0.5 reefed, 6 after Doherr); false: 1 for slotted and cross, 2 for solid textile">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="beta_user" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent beta given by the user (> 0, Eq. 3); used only when $use_beta is true">
      <Real unit="1" start="2" min="0.1" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="CDA_i" causality="parameter" variability="fixed" initial="exact" description="Drag area already present at line stretch (CDA)_i (a pilot chute, or the vehicle's own; &gt;= 0 and &lt;= (CDA)0); 0 in the paper. Before line stretch the canopy pulls nothing">
      <Real unit="m2" start="0" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="D0" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective nominal diameter D0 (Eq. 8, or $D0_user)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="CD0" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective drag coefficient CD0">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="n" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective filling parameter n">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="beta" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective inflation exponent beta">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="CDA0" causality="calculatedParameter" variability="fixed" initial="calculated" description="Full drag area (CDA)0 = CD0*pi*D0^2/4">
      <Real unit="m2"/>
    </ScalarVariable>
    <ScalarVariable name="reef_stages" causality="parameter" variability="fixed" initial="exact" description="Number of reefed stages K (0 to 3): the canopy opens through K + 1 stages, stage k + 1 starting when reefing line k is cut, $reef_time_k after line stretch; 0 = no reefing (Eq. 3 as in the paper)">
      <Integer start="0" min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="reef_ratio_1" causality="parameter" variability="fixed" initial="exact" description="Drag area of reefed stage 1 over the full one, (CDA)/(CDA)0, strictly between 0 and 1; used when $reef_stages &gt;= 1">
      <Real unit="1" start="0.1" min="1e-6" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="reef_ratio_2" causality="parameter" variability="fixed" initial="exact" description="Drag area of reefed stage 2 over the full one, (CDA)/(CDA)0, strictly between 0 and 1 and above $reef_ratio_1; used when $reef_stages &gt;= 2">
      <Real unit="1" start="0.3" min="1e-6" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="reef_ratio_3" causality="parameter" variability="fixed" initial="exact" description="Drag area of reefed stage 3 over the full one, (CDA)/(CDA)0, strictly between 0 and 1 and above $reef_ratio_2; used when $reef_stages &gt;= 3">
      <Real unit="1" start="0.6" min="1e-6" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="reef_time_1" causality="parameter" variability="fixed" initial="exact" description="Cut of reefing line 1, after line stretch (&gt; 0): stage 2 starts then, from the drag area reached and with the airspeed then; used when $reef_stages &gt;= 1">
      <Real unit="s" start="2" min="1e-6" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="reef_time_2" causality="parameter" variability="fixed" initial="exact" description="Cut of reefing line 2, after line stretch (&gt; 0, and after $reef_time_1): stage 3 starts then, from the drag area reached and with the airspeed then; used when $reef_stages &gt;= 2">
      <Real unit="s" start="4" min="1e-6" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="reef_time_3" causality="parameter" variability="fixed" initial="exact" description="Cut of reefing line 3, after line stretch (&gt; 0, and after $reef_time_2): stage 4 starts then, from the drag area reached and with the airspeed then; used when $reef_stages &gt;= 3">
      <Real unit="s" start="6" min="1e-6" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="reef_n_1" causality="parameter" variability="fixed" initial="exact" description="Filling parameter of reefed stage 1: it fills in n*D0/V, V the airspeed at its start (Eq. 2 per stage); 0 = the canopy's n, else at least $n_user's minimum; used when $reef_stages &gt;= 1">
      <Real unit="1" start="0" min="0" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="reef_n_2" causality="parameter" variability="fixed" initial="exact" description="Filling parameter of reefed stage 2: it fills in n*D0/V, V the airspeed at its start (Eq. 2 per stage); 0 = the canopy's n, else at least $n_user's minimum; used when $reef_stages &gt;= 2">
      <Real unit="1" start="0" min="0" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="reef_n_3" causality="parameter" variability="fixed" initial="exact" description="Filling parameter of reefed stage 3: it fills in n*D0/V, V the airspeed at its start (Eq. 2 per stage); 0 = the canopy's n, else at least $n_user's minimum; used when $reef_stages &gt;= 3">
      <Real unit="1" start="0" min="0" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="reef_beta_1" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent of reefed stage 1 (Eq. 3 per stage); 0 = the canopy's beta, else at least $beta_user's minimum; used when $reef_stages &gt;= 1">
      <Real unit="1" start="0" min="0" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="reef_beta_2" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent of reefed stage 2 (Eq. 3 per stage); 0 = the canopy's beta, else at least $beta_user's minimum; used when $reef_stages &gt;= 2">
      <Real unit="1" start="0" min="0" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="reef_beta_3" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent of reefed stage 3 (Eq. 3 per stage); 0 = the canopy's beta, else at least $beta_user's minimum; used when $reef_stages &gt;= 3">
      <Real unit="1" start="0" min="0" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="stage" causality="output" variability="discrete" initial="calculated" description="Stage now filling or held: 0 before line stretch, 1 from line stretch (the first reefed stage, or the whole canopy without reefing) to $reef_stages + 1 (the full canopy); it keeps its value after a release">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="F_max_1" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 1: the running maximum of the canopy's drag force over the stage's interval, located exactly (not sampled); 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_max_2" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 2: the running maximum of the canopy's drag force over the stage's interval, located exactly (not sampled); 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_max_3" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 3: the running maximum of the canopy's drag force over the stage's interval, located exactly (not sampled); 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_max_4" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 4: the running maximum of the canopy's drag force over the stage's interval, located exactly (not sampled); 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="t_O_1" causality="output" variability="continuous" initial="calculated" description="Instant of $F_max_1, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_O_2" causality="output" variability="continuous" initial="calculated" description="Instant of $F_max_2, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_O_3" causality="output" variability="continuous" initial="calculated" description="Instant of $F_max_3, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_O_4" causality="output" variability="continuous" initial="calculated" description="Instant of $F_max_4, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
</Block>

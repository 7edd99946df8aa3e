<?xml version="1.0" encoding="UTF-8"?>
<!-- The single source of truth for ParachuteForce's variables: build.rs reads this file and
     generates the value references, start values, variable table and GUID that the code uses
     (src/force_description.rs), and checks the Canopy items against data/canopies.csv. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ParachuteForce"
  guid="{b3d7e0a2-5c41-4f8e-a6d9-2e7f1c3b9a54}"
  description="The canopy of Mohaghegh and Jahannama as a force element for a vehicle model: the air-relative velocity v of the attachment point and the density rho in, the drag force F = -0.5*rho*(CDA)(t)*|v|*v out. Line stretch t_ls is the first instant at which deploy is true (and |v| &gt; 0); t_f = n*D0/|v(t_ls)| (Eq. 2); (CDA)(t) = (CDA)_i + ((CDA)0 - (CDA)_i)*((t - t_ls)/t_f)^beta while filling (Eq. 3); D0 sized by Eq. 8 for m, g, rho_s and V_s."
  author="Parachute FMU developers"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="parachute (Rust)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <!-- Model Exchange: no continuous states; a time event at t_ls + t_f; deploy is a discrete
       input, taken in event mode. -->
  <ModelExchange
    modelIdentifier="ParachuteForce"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <!-- Co-Simulation: inputs held over a step, or straight lines with first-order input
       derivatives; the end of filling is a breakpoint inside a step. -->
  <CoSimulation
    modelIdentifier="ParachuteForce"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>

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

  <LogCategories>
    <Category name="logEvents" description="End of filling, opening shock and steady instant as they are passed"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: bad input, calls in the wrong state (always logged)"/>
    <Category name="logCalls" description="Every fmi2 call with its arguments"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="time" valueReference="1" causality="independent" variability="continuous" description="Simulation time">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="canopy" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Canopy type (Table 1): gives CD0 (middle of its range), n and beta unless use_CD0, use_n or use_beta override them">
      <Enumeration declaredType="Canopy" start="3"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="canopy_no" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="Canopy type as a plain Integer (Table 1 row 1..16), for importers that do not show Enumerations (Ecos, libcosim): when not 0 it overrides canopy; 0 = use canopy">
      <Integer start="0" min="0" max="16"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="m" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="Suspended mass m (&gt; 0) that Eq. 8 sizes the canopy for">
      <Real unit="kg" start="100" min="1e-3" max="1e7"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="V_s" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="Design steady descent velocity V_s (&gt; 0): sizes D0 by Eq. 8 unless use_D0 is true">
      <Real unit="m/s" start="10" min="1e-2" max="1e3"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="rho_s" valueReference="6" causality="parameter" variability="fixed" initial="exact" description="Air density rho_s (&gt; 0) that Eq. 8 sizes the canopy for (the input rho drives the force)">
      <Real unit="kg/m3" start="1.2" min="1e-5" max="1e2"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="g" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="Gravity acceleration g (&gt; 0) that Eq. 8 sizes the canopy for">
      <Real unit="m/s2" start="9.81" min="1e-3" max="1e3"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="use_D0" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="true: the nominal diameter is D0_user; false: D0 is sized by Eq. 8 from m, g, rho_s, CD0 and V_s">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="D0_user" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="Nominal diameter D0 given by the user (&gt; 0); used only when use_D0 is true">
      <Real unit="m" start="10" min="1e-3" max="1e3"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="use_CD0" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="true: the drag coefficient is CD0_user; false: the middle of the canopy's Table 1 range">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="CD0_user" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Drag coefficient CD0 given by the user (&gt; 0); used only when use_CD0 is true">
      <Real unit="1" start="0.8" min="1e-3" max="10"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="use_n" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="true: the filling parameter is n_user; false: the canopy's Table 1 value">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="n_user" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Filling parameter n given by the user (&gt; 0, Eq. 2); used only when use_n is true">
      <Real unit="1" start="8" min="1e-2" max="1e3"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="use_beta" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="true: the inflation exponent is beta_user (e.g. 0.5 reefed, 6 after Doherr); false: 1 for slotted and cross, 2 for solid textile">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="beta_user" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent beta given by the user (&gt; 0, Eq. 3); used only when use_beta is true">
      <Real unit="1" start="2" min="0.1" max="20"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="CDA_i" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Drag area present at line stretch (CDA)_i (pilot chute; &gt;= 0 and &lt;= (CDA)0); 0 in the paper. Before line stretch the element pulls nothing">
      <Real unit="m2" start="0" min="0" max="1e6"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="D0" valueReference="17" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective nominal diameter D0 (Eq. 8, or D0_user)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="CD0" valueReference="18" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective drag coefficient CD0">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="n" valueReference="19" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective filling parameter n">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="beta" valueReference="20" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective inflation exponent beta">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="CDA0" valueReference="21" causality="calculatedParameter" variability="fixed" initial="calculated" description="Full drag area (CDA)0 = CD0*pi*D0^2/4">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="v_x" valueReference="22" causality="input" variability="continuous" description="Air-relative velocity of the attachment point, x component, in the master's right-handed frame">
      <Real unit="m/s" start="0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="v_y" valueReference="23" causality="input" variability="continuous" description="Air-relative velocity of the attachment point, y component">
      <Real unit="m/s" start="0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="v_z" valueReference="24" causality="input" variability="continuous" description="Air-relative velocity of the attachment point, z component (the start value is the paper's drop at V0 = 100 m/s with z downwards)">
      <Real unit="m/s" start="100" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="rho" valueReference="25" causality="input" variability="continuous" description="Air density at the canopy (&gt;= 0; 0 pulls nothing), e.g. from an atmosphere model">
      <Real unit="kg/m3" start="1.2" min="0" max="1e2"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="deploy" valueReference="26" causality="input" variability="discrete" description="Deployment trigger: line stretch is the first instant at which deploy is true and the airspeed |v| is not 0 (start true: line stretch at the start time); once deployed the canopy stays deployed and a later false changes nothing">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="F_x" valueReference="27" causality="output" variability="continuous" initial="calculated" description="Drag force on the vehicle, x component: F = -0.5*rho*(CDA)(t)*|v|*v">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="F_y" valueReference="28" causality="output" variability="continuous" initial="calculated" description="Drag force on the vehicle, y component">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="F_z" valueReference="29" causality="output" variability="continuous" initial="calculated" description="Drag force on the vehicle, z component">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="F_D" valueReference="30" causality="output" variability="continuous" initial="calculated" description="Magnitude of the drag force F_D = 0.5*rho*(CDA)(t)*|v|^2 (Eq. 4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="CDA" valueReference="31" causality="output" variability="continuous" initial="calculated" description="Drag area (CDA)(t) (Eq. 3 of the stage in progress); 0 while stowed and once released">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="phase" valueReference="32" causality="output" variability="discrete" initial="calculated" description="0 stowed, 1 filling (a stage), 2 inflated (the full canopy, filled), 3 reefed (a reefed stage filled, holding its drag area until its cut), 4 released">
      <Integer/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="t_ls" valueReference="33" causality="output" variability="discrete" initial="calculated" description="Instant of line stretch t_ls; 0 while stowed">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="t_f" valueReference="34" causality="output" variability="discrete" initial="calculated" description="Filling time of the first stage t_f = n*D0/|v(t_ls)| (Eq. 2; with reefing, n is reef_n_1); 0 while stowed">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="F_max" valueReference="35" causality="output" variability="continuous" initial="calculated" description="Opening shock: the running maximum of F_D since line stretch (a rise of less than 1e-12 of it is rounding, not a new maximum), located exactly on the input path in Co-Simulation; in Model Exchange over the accepted points (completed integrator steps and events); 0 while stowed">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="t_O" valueReference="36" causality="output" variability="continuous" initial="calculated" description="Instant at which F_max was reached, measured from line stretch; 0 while stowed">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="in_validity_range" valueReference="37" causality="output" variability="discrete" initial="calculated" description="true unless the canopy left the range Eq. 2 is validated for: a line stretch or a later reefed stage's start (its cut) at an airspeed outside 46 to 152 m/s, or a design mass ratio rho_s*(CDA)0^1.5/m above 10; a warning in logStatusWarning says which when it happens (at initialization, at line stretch, at the cut), and the model computes the same">
      <Boolean/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="release" valueReference="38" causality="input" variability="discrete" description="Release (cut-away) trigger: from the first instant at which release is true the canopy is gone and the force is exactly 0 for good (once released, a later false changes nothing); released before line stretch, the canopy never opens. F_max and the stages' peaks keep what they saw">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="reef_stages" valueReference="39" causality="parameter" variability="fixed" initial="exact" description="Number of reefed stages K (0 to 3): the canopy opens through K + 1 stages, stage k + 1 starting when reefing line k is cut, reef_time_k after line stretch; 0 = no reefing (Eq. 3 as in the paper)">
      <Integer start="0" min="0" max="3"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="reef_ratio_1" valueReference="40" causality="parameter" variability="fixed" initial="exact" description="Drag area of reefed stage 1 over the full one, (CDA)/(CDA)0, strictly between 0 and 1; used when reef_stages &gt;= 1">
      <Real unit="1" start="0.1" min="0" max="1"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="reef_ratio_2" valueReference="41" causality="parameter" variability="fixed" initial="exact" description="Drag area of reefed stage 2 over the full one, (CDA)/(CDA)0, strictly between 0 and 1 and above reef_ratio_1; used when reef_stages &gt;= 2">
      <Real unit="1" start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="reef_ratio_3" valueReference="42" causality="parameter" variability="fixed" initial="exact" description="Drag area of reefed stage 3 over the full one, (CDA)/(CDA)0, strictly between 0 and 1 and above reef_ratio_2; used when reef_stages &gt;= 3">
      <Real unit="1" start="0.6" min="0" max="1"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="reef_time_1" valueReference="43" causality="parameter" variability="fixed" initial="exact" description="Cut of reefing line 1, after line stretch (&gt; 0): stage 2 starts then, from the drag area reached and with the airspeed then; used when reef_stages &gt;= 1">
      <Real unit="s" start="2" min="0" max="1e5"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="reef_time_2" valueReference="44" causality="parameter" variability="fixed" initial="exact" description="Cut of reefing line 2, after line stretch (&gt; 0, and after reef_time_1): stage 3 starts then, from the drag area reached and with the airspeed then; used when reef_stages &gt;= 2">
      <Real unit="s" start="4" min="0" max="1e5"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="reef_time_3" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="Cut of reefing line 3, after line stretch (&gt; 0, and after reef_time_2): stage 4 starts then, from the drag area reached and with the airspeed then; used when reef_stages &gt;= 3">
      <Real unit="s" start="6" min="0" max="1e5"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="reef_n_1" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="Filling parameter of reefed stage 1: it fills in n*D0/|v|, |v| the airspeed at its start (Eq. 2 per stage); 0 = the canopy's n; used when reef_stages &gt;= 1">
      <Real unit="1" start="0" min="0" max="1e3"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="reef_n_2" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="Filling parameter of reefed stage 2: it fills in n*D0/|v|, |v| the airspeed at its start (Eq. 2 per stage); 0 = the canopy's n; used when reef_stages &gt;= 2">
      <Real unit="1" start="0" min="0" max="1e3"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="reef_n_3" valueReference="48" causality="parameter" variability="fixed" initial="exact" description="Filling parameter of reefed stage 3: it fills in n*D0/|v|, |v| the airspeed at its start (Eq. 2 per stage); 0 = the canopy's n; used when reef_stages &gt;= 3">
      <Real unit="1" start="0" min="0" max="1e3"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="reef_beta_1" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent of reefed stage 1 (Eq. 3 per stage); 0 = the canopy's beta; used when reef_stages &gt;= 1">
      <Real unit="1" start="0" min="0" max="20"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="reef_beta_2" valueReference="50" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent of reefed stage 2 (Eq. 3 per stage); 0 = the canopy's beta; used when reef_stages &gt;= 2">
      <Real unit="1" start="0" min="0" max="20"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="reef_beta_3" valueReference="51" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent of reefed stage 3 (Eq. 3 per stage); 0 = the canopy's beta; used when reef_stages &gt;= 3">
      <Real unit="1" start="0" min="0" max="20"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="stage" valueReference="52" causality="output" variability="discrete" initial="calculated" description="Stage now filling or held: 0 before line stretch, 1 from line stretch (the first reefed stage, or the whole canopy without reefing) to reef_stages + 1 (the full canopy); it keeps its value after release">
      <Integer/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="F_max_1" valueReference="53" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 1: the running maximum of F_D over the stage's interval (to 1e-12, as F_max), located exactly on the input path in Co-Simulation; 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="F_max_2" valueReference="54" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 2: the running maximum of F_D over the stage's interval (to 1e-12, as F_max), located exactly on the input path in Co-Simulation; 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="F_max_3" valueReference="55" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 3: the running maximum of F_D over the stage's interval (to 1e-12, as F_max), located exactly on the input path in Co-Simulation; 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="F_max_4" valueReference="56" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 4: the running maximum of F_D over the stage's interval (to 1e-12, as F_max), located exactly on the input path in Co-Simulation; 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="t_O_1" valueReference="57" causality="output" variability="continuous" initial="calculated" description="Instant of F_max_1, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="t_O_2" valueReference="58" causality="output" variability="continuous" initial="calculated" description="Instant of F_max_2, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="t_O_3" valueReference="59" causality="output" variability="continuous" initial="calculated" description="Instant of F_max_3, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="t_O_4" valueReference="60" causality="output" variability="continuous" initial="calculated" description="Instant of F_max_4, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- Exact dependencies on the inputs v_x = 22, v_y = 23, v_z = 24, rho = 25 and deploy = 26
         and release = 38 (time is implicit): deploy acts through a pending line stretch, v through t_f; t_O is 0
         at line stretch whether pending or not, so it does not depend on deploy. A pending release
         zeroes the force (F, F_D, CDA, phase) and, pending at the same instant as a line stretch,
         keeps the canopy stowed (F_max, t_f, stage); it only lowers F_D, so no peak's instant
         depends on it. A later stage's peak (F_max_2..4) depends on the airspeed and density only:
         a line stretch is long past. -->
    <Outputs>
      <Unknown index="27" dependencies="22 23 24 25 26 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="22 23 24 25 26 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="22 23 24 25 26 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="22 23 24 25 26 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="26 38" dependenciesKind="dependent dependent"/>
      <Unknown index="32" dependencies="26 38" dependenciesKind="dependent dependent"/>
      <Unknown index="33" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="22 23 24 26 38" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="22 23 24 25 26 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="22 23 24 25" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="26 38" dependenciesKind="dependent dependent"/>
      <Unknown index="53" dependencies="22 23 24 25 26 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="22 23 24 25" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="22 23 24 25" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="22 23 24 25" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="22 23 24 25" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="22 23 24 25" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="22 23 24 25" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="22 23 24 25" dependenciesKind="dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

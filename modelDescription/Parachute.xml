<?xml version="1.0" encoding="UTF-8"?>
<!-- The single source of truth for the FMU's variables: the generator (build.rs) reads this file and generates
     the value references, start values, variable table, enumeration items and GUID that the
     code uses. Edit here, never in the code. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Parachute"
  guid="{6f1c2b8e-4a57-4d0b-9c3e-8e2a5d1f0b71}"
  description="Parachute inflation and descent after Mohaghegh and Jahannama, 'Decisive Roll of Filling Time on Classification of Parachute Types': t_f = n*D0/V0 (Eq. 2), (CDA)(t) = (CDA)_i + ((CDA)0 - (CDA)_i)*(t/t_f)^beta while filling (Eq. 3), m*dV/dt = m*g - 0.5*rho*(CDA)(t)*V^2 (Eq. 5). Time t = startTime is line stretch."
  author="Parachute FMU developers"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="parachute (Rust)"
  variableNamingConvention="flat"
  numberOfEventIndicators="2">

  <!-- Model Exchange: states V and x; time event at t = t_f; event indicators: dF_D/dt (the
       opening-shock peak) and the steady criterion. -->
  <ModelExchange
    modelIdentifier="Parachute"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <CoSimulation
    modelIdentifier="Parachute"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="2"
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
    <ScalarVariable name="time" valueReference="1" causality="independent" variability="continuous" description="Simulation time; line stretch is at the experiment's start time">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="canopy" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Canopy type (Table 1): gives CD0 (middle of its range), n and beta unless use_CD0, use_n or use_beta override them">
      <Enumeration declaredType="Canopy" start="3"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="m" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="Total recovery mass m (> 0)">
      <Real unit="kg" start="100" min="1e-3" max="1e7"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="V0" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="Velocity at line stretch V0 (> 0, downwards), Eq. 7">
      <Real unit="m/s" start="100" min="1e-2" max="1e4"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="V_s" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="Design steady descent velocity V_s (> 0): sizes D0 by Eq. 8 unless use_D0 is true">
      <Real unit="m/s" start="10" min="1e-2" max="1e3"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="rho" valueReference="6" causality="parameter" variability="fixed" initial="exact" description="Air density rho (> 0), constant over the descent">
      <Real unit="kg/m3" start="1.2" min="1e-5" max="1e2"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="g" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="Gravity acceleration g (> 0)">
      <Real unit="m/s2" start="9.81" min="1e-3" max="1e3"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="SF" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="Steady factor SF (> 1): the descent is steady from the first t &gt;= t_f with |V/V_t - 1| &lt;= SF - 1">
      <Real unit="1" start="1.01" max="10"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="use_D0" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="true: the nominal diameter is D0_user; false: D0 is sized by Eq. 8 from m, g, rho, CD0 and V_s">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="D0_user" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Nominal diameter D0 given by the user (> 0); used only when use_D0 is true">
      <Real unit="m" start="10" min="1e-3" max="1e3"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="use_CD0" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="true: the drag coefficient is CD0_user; false: the middle of the canopy's Table 1 range">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="CD0_user" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Drag coefficient CD0 given by the user (> 0); used only when use_CD0 is true">
      <Real unit="1" start="0.8" min="1e-3" max="10"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="use_n" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="true: the filling parameter is n_user; false: the canopy's Table 1 value">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="n_user" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="Filling parameter n given by the user (> 0, Eq. 2); used only when use_n is true">
      <Real unit="1" start="8" min="1e-2" max="1e3"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="use_beta" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="true: the inflation exponent is beta_user (e.g. 0.5 reefed, 6 after Doherr); false: 1 for slotted and cross, 2 for solid textile">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="beta_user" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent beta given by the user (> 0, Eq. 3); used only when use_beta is true">
      <Real unit="1" start="2" min="0.1" max="20"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="CDA_i" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="Drag area already present at line stretch (CDA)_i (vehicle, pilot chute; &gt;= 0 and &lt;= (CDA)0); 0 in the paper">
      <Real unit="m2" start="0" min="0" max="1e6"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="D0" valueReference="18" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective nominal diameter D0 (Eq. 8, or D0_user)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="CD0" valueReference="19" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective drag coefficient CD0">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="n" valueReference="20" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective filling parameter n">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="beta" valueReference="21" causality="calculatedParameter" variability="fixed" initial="calculated" description="Effective inflation exponent beta">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="CDA0" valueReference="22" causality="calculatedParameter" variability="fixed" initial="calculated" description="Full drag area (CDA)0 = CD0*pi*D0^2/4">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="t_f" valueReference="23" causality="calculatedParameter" variability="fixed" initial="calculated" description="Filling time t_f = n*D0/V0 (Eq. 2)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="V_t" valueReference="24" causality="calculatedParameter" variability="fixed" initial="calculated" description="Terminal velocity with the full drag area, sqrt(2*m*g/(rho*(CDA)0))">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="R_m" valueReference="25" causality="calculatedParameter" variability="fixed" initial="calculated" description="Mass ratio R_m = rho*(CDA)0^1.5/m">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="V" valueReference="26" causality="output" variability="continuous" initial="calculated" description="Velocity V (downwards)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="x" valueReference="27" causality="output" variability="continuous" initial="calculated" description="Distance travelled since line stretch x">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="F_D" valueReference="28" causality="output" variability="continuous" initial="calculated" description="Drag force F_D = 0.5*rho*(CDA)(t)*V^2 (Eq. 4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="a" valueReference="29" causality="output" variability="continuous" initial="calculated" description="Acceleration dV/dt = g - F_D/m (downwards positive; negative while decelerating)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="CDA" valueReference="30" causality="output" variability="continuous" initial="calculated" description="Drag area (CDA)(t) (Eq. 3)">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="F_max" valueReference="31" causality="output" variability="continuous" initial="calculated" description="Opening shock: the running maximum of F_D since line stretch, located exactly (not sampled)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="t_O" valueReference="32" causality="output" variability="continuous" initial="calculated" description="Instant of F_max, measured from line stretch">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="a_max_g" valueReference="33" causality="output" variability="continuous" initial="calculated" description="Maximum deceleration so far in multiples of g: F_max/(m*g) - 1 (the paper's 'maximum acceleration, g')">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="steady" valueReference="34" causality="output" variability="discrete" initial="calculated" description="true from the steady instant t_steady on">
      <Boolean/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="t_steady" valueReference="35" causality="output" variability="discrete" initial="calculated" description="Steady instant since line stretch (first t &gt;= t_f with |V/V_t - 1| &lt;= SF - 1), exact; 0 until reached">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="x_steady" valueReference="36" causality="output" variability="discrete" initial="calculated" description="Steady distance: x at t_steady (the paper's 'steady distance'); 0 until reached">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="der(V)" valueReference="37" causality="local" variability="continuous" initial="calculated" description="Derivative of the state V: dV/dt = g - 0.5*rho*(CDA)(t)*V^2/m (Eq. 5)">
      <Real unit="m/s2" derivative="26"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="der(x)" valueReference="38" causality="local" variability="continuous" initial="calculated" description="Derivative of the state x: dx/dt = V">
      <Real unit="m/s" derivative="27"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="canopy_no" valueReference="39" causality="parameter" variability="fixed" initial="exact" description="Canopy type as a plain Integer (Table 1 row 1..16), for importers that do not show Enumerations (Ecos): when not 0 it overrides canopy; 0 = use canopy">
      <Integer start="0" min="0" max="16"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="z_shock" valueReference="40" causality="local" variability="continuous" initial="calculated" description="Event indicator 1 (Model Exchange): dF_D/dt scaled, whose fall through 0 is the opening-shock peak; from t_f on -1 or 1, the sign it had there (nothing left to find). Co-Simulation gives the same function of its descent">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="z_steady" valueReference="41" causality="local" variability="continuous" initial="calculated" description="Event indicator 2 (Model Exchange): the steady criterion SF - 1 - |V/V_t - 1| from t_f on (-1 before), whose rise through 0 is the steady instant; once steady, -1 or 1 (nothing left to find)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="in_validity_range" valueReference="42" causality="output" variability="discrete" initial="calculated" description="true while the descent lies where Eq. 2 is validated: V0 from 46 to 152 m/s, the mass ratio R_m up to 10, and each later reefed stage started (at its cut) at an airspeed from 46 to 152 m/s; if not, a warning in logStatusWarning says which when it happens (at initialization, at the cut), and the model computes the same">
      <Boolean/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="reef_stages" valueReference="43" causality="parameter" variability="fixed" initial="exact" description="Number of reefed stages K (0 to 3): the canopy opens through K + 1 stages, stage k + 1 starting when reefing line k is cut at reef_time_k; 0 = no reefing (Eq. 3 as in the paper)">
      <Integer start="0" min="0" max="3"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="reef_ratio_1" valueReference="44" causality="parameter" variability="fixed" initial="exact" description="Drag area of reefed stage 1 over the full one, (CDA)/(CDA)0, strictly between 0 and 1; used when reef_stages &gt;= 1">
      <Real unit="1" start="0.1" min="0" max="1"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="reef_ratio_2" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="Drag area of reefed stage 2 over the full one, (CDA)/(CDA)0, strictly between 0 and 1 and above reef_ratio_1; used when reef_stages &gt;= 2">
      <Real unit="1" start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="reef_ratio_3" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="Drag area of reefed stage 3 over the full one, (CDA)/(CDA)0, strictly between 0 and 1 and above reef_ratio_2; used when reef_stages &gt;= 3">
      <Real unit="1" start="0.6" min="0" max="1"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="reef_time_1" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="Cut of reefing line 1, since line stretch (&gt; 0): stage 2 starts then, from the drag area reached; used when reef_stages &gt;= 1">
      <Real unit="s" start="2" min="0" max="1e5"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="reef_time_2" valueReference="48" causality="parameter" variability="fixed" initial="exact" description="Cut of reefing line 2, since line stretch (&gt; 0, and after reef_time_1): stage 3 starts then, from the drag area reached; used when reef_stages &gt;= 2">
      <Real unit="s" start="4" min="0" max="1e5"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="reef_time_3" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="Cut of reefing line 3, since line stretch (&gt; 0, and after reef_time_2): stage 4 starts then, from the drag area reached; used when reef_stages &gt;= 3">
      <Real unit="s" start="6" min="0" max="1e5"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="reef_n_1" valueReference="50" causality="parameter" variability="fixed" initial="exact" description="Filling parameter of reefed stage 1: it fills in n*D0/V, V the airspeed at its start (Eq. 2 per stage); 0 = the canopy's n; used when reef_stages &gt;= 1">
      <Real unit="1" start="0" min="0" max="1e3"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="reef_n_2" valueReference="51" causality="parameter" variability="fixed" initial="exact" description="Filling parameter of reefed stage 2: it fills in n*D0/V, V the airspeed at its start (Eq. 2 per stage); 0 = the canopy's n; used when reef_stages &gt;= 2">
      <Real unit="1" start="0" min="0" max="1e3"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="reef_n_3" valueReference="52" causality="parameter" variability="fixed" initial="exact" description="Filling parameter of reefed stage 3: it fills in n*D0/V, V the airspeed at its start (Eq. 2 per stage); 0 = the canopy's n; used when reef_stages &gt;= 3">
      <Real unit="1" start="0" min="0" max="1e3"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="reef_beta_1" valueReference="53" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent of reefed stage 1 (Eq. 3 per stage); 0 = the canopy's beta; used when reef_stages &gt;= 1">
      <Real unit="1" start="0" min="0" max="20"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="reef_beta_2" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent of reefed stage 2 (Eq. 3 per stage); 0 = the canopy's beta; used when reef_stages &gt;= 2">
      <Real unit="1" start="0" min="0" max="20"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="reef_beta_3" valueReference="55" causality="parameter" variability="fixed" initial="exact" description="Inflation exponent of reefed stage 3 (Eq. 3 per stage); 0 = the canopy's beta; used when reef_stages &gt;= 3">
      <Real unit="1" start="0" min="0" max="20"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="stage" valueReference="56" causality="output" variability="discrete" initial="calculated" description="Stage now filling or held: 1 from line stretch (the first reefed stage, or the whole canopy without reefing) to reef_stages + 1 (the full canopy)">
      <Integer/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="F_max_1" valueReference="57" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 1: the running maximum of F_D over the stage's interval, located exactly (not sampled); 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="F_max_2" valueReference="58" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 2: the running maximum of F_D over the stage's interval, located exactly (not sampled); 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="F_max_3" valueReference="59" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 3: the running maximum of F_D over the stage's interval, located exactly (not sampled); 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="F_max_4" valueReference="60" causality="output" variability="continuous" initial="calculated" description="Peak drag force of stage 4: the running maximum of F_D over the stage's interval, located exactly (not sampled); 0 before the stage starts or if the design has fewer stages">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="t_O_1" valueReference="61" causality="output" variability="continuous" initial="calculated" description="Instant of F_max_1, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="t_O_2" valueReference="62" causality="output" variability="continuous" initial="calculated" description="Instant of F_max_2, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="t_O_3" valueReference="63" causality="output" variability="continuous" initial="calculated" description="Instant of F_max_3, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="t_O_4" valueReference="64" causality="output" variability="continuous" initial="calculated" description="Instant of F_max_4, measured from line stretch; 0 before the stage starts or if the design has fewer stages">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- Exact dependencies on the knowns (the states V = 26 and x = 27; time is implicit). -->
    <Outputs>
      <Unknown index="26" dependencies="26" dependenciesKind="constant"/>
      <Unknown index="27" dependencies="27" dependenciesKind="constant"/>
      <Unknown index="28" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="58" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="59" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="60" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="37" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="38" dependencies="26" dependenciesKind="constant"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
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
      <Unknown index="38"/>
      <Unknown index="42"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

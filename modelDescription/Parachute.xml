<?xml version="1.0" encoding="UTF-8"?>
<!-- Parachute's own variables and its canopy: the source of the FMU's variables. The generator (fmi-layer's generate, run by
     build.rs) assembles it into the complete modelDescription.xml: the canopy block
     (modelDescription/blocks/Canopy.xml) where it is included, every variable numbered by
     position, the names in ModelStructure as indices; and it generates the value references,
     start values, variable table and parameter record the code uses. Edit here, never in the
     code. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Parachute"
  guid="{4ae162e3-6af4-49d5-8266-2176245d0d07}"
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

  <LogCategories>
    <Category name="logEvents" description="End of filling, opening shock and steady instant as they are passed"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: bad input, calls in the wrong state (always logged)"/>
    <Category name="logCalls" description="Every fmi2 call with its arguments"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>

  <ModelVariables>
    <ScalarVariable name="time" causality="independent" variability="continuous" description="Simulation time; line stretch is at the experiment's start time">
      <Real unit="s"/>
    </ScalarVariable>
    <Include block="Canopy" prefix=""/>
    <ScalarVariable name="m" causality="parameter" variability="fixed" initial="exact" description="Total recovery mass m (> 0)">
      <Real unit="kg" start="100" min="1e-3" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="V0" causality="parameter" variability="fixed" initial="exact" description="Velocity at line stretch V0 (> 0, downwards), Eq. 7">
      <Real unit="m/s" start="100" min="1e-2" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="rho" causality="parameter" variability="fixed" initial="exact" description="Air density rho (> 0), constant over the descent">
      <Real unit="kg/m3" start="1.2" min="1e-5" max="1e2"/>
    </ScalarVariable>
    <ScalarVariable name="g" causality="parameter" variability="fixed" initial="exact" description="Gravity acceleration g (> 0)">
      <Real unit="m/s2" start="9.81" min="1e-3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="SF" causality="parameter" variability="fixed" initial="exact" description="Steady factor SF (> 1): the descent is steady from the first t at or after the full canopy has filled (the last stage's fill end; t_f without reefing) with |V/V_t - 1| &lt;= SF - 1">
      <Real unit="1" start="1.01" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="t_f" causality="calculatedParameter" variability="fixed" initial="calculated" description="Filling time of the first stage t_f = n*D0/V0 (Eq. 2; with reefing, n is reef_n_1 when given), as in ParachuteForce">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="V_t" causality="calculatedParameter" variability="fixed" initial="calculated" description="Terminal velocity with the full drag area, sqrt(2*m*g/(rho*(CDA)0))">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="R_m" causality="calculatedParameter" variability="fixed" initial="calculated" description="Mass ratio R_m = rho*(CDA)0^1.5/m">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V" causality="output" variability="continuous" initial="calculated" description="Velocity V (downwards)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x" causality="output" variability="continuous" initial="calculated" description="Distance travelled since line stretch x">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F_D" causality="output" variability="continuous" initial="calculated" description="Drag force F_D = 0.5*rho*(CDA)(t)*V^2 (Eq. 4)">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="a" causality="output" variability="continuous" initial="calculated" description="Acceleration dV/dt = g - F_D/m (downwards positive; negative while decelerating)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="CDA" causality="output" variability="continuous" initial="calculated" description="Drag area (CDA)(t) (Eq. 3)">
      <Real unit="m2"/>
    </ScalarVariable>
    <ScalarVariable name="F_max" causality="output" variability="continuous" initial="calculated" description="Opening shock: the running maximum of F_D since line stretch, located exactly (not sampled)">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="t_O" causality="output" variability="continuous" initial="calculated" description="Instant of F_max, measured from line stretch">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="a_max_g" causality="output" variability="continuous" initial="calculated" description="Maximum deceleration so far in multiples of g: F_max/(m*g) - 1 (the paper's 'maximum acceleration, g')">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="steady" causality="output" variability="discrete" initial="calculated" description="true from the steady instant t_steady on">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="t_steady" causality="output" variability="discrete" initial="calculated" description="Steady instant since line stretch (the first t at or after the full canopy has filled with |V/V_t - 1| &lt;= SF - 1), exact; 0 until reached">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="x_steady" causality="output" variability="discrete" initial="calculated" description="Steady distance: x at t_steady (the paper's 'steady distance'); 0 until reached">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="der(V)" causality="local" variability="continuous" initial="calculated" description="Derivative of the state V: dV/dt = g - 0.5*rho*(CDA)(t)*V^2/m (Eq. 5)">
      <Real unit="m/s2" derivative="V"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" causality="local" variability="continuous" initial="calculated" description="Derivative of the state x: dx/dt = V">
      <Real unit="m/s" derivative="x"/>
    </ScalarVariable>
    <ScalarVariable name="z_shock" causality="local" variability="continuous" initial="calculated" description="Event indicator 1 (Model Exchange): dF_D/dt scaled, whose fall through 0 is the opening-shock peak; from t_f on -1 or 1, the sign it had there (nothing left to find). Co-Simulation gives the same function of its descent">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="z_steady" causality="local" variability="continuous" initial="calculated" description="Event indicator 2 (Model Exchange): the steady criterion SF - 1 - |V/V_t - 1| from t_f on (-1 before), whose rise through 0 is the steady instant; once steady, -1 or 1 (nothing left to find)">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="in_validity_range" causality="output" variability="discrete" initial="calculated" description="true if the opening lies where Eq. 2 is validated: V0 from 46 to 152 m/s and the mass ratio R_m up to 10 (if not, ExitInitializationMode returns Warning and says which in logStatusWarning); a later reefed stage that starts outside 46 to 152 m/s with the canopy's n is warned about at its cut (the step or event returns Warning) and leaves this flag as it is: a reefed design's fill constants are the user's, from tests. The model computes the same either way">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- Exact dependencies on the knowns (the states V and x; time is implicit), by name. -->
    <Outputs>
      <Unknown name="V" dependencies="V" dependenciesKind="constant"/>
      <Unknown name="x" dependencies="x" dependenciesKind="constant"/>
      <Unknown name="F_D" dependencies="V" dependenciesKind="dependent"/>
      <Unknown name="a" dependencies="V" dependenciesKind="dependent"/>
      <Unknown name="CDA" dependencies="" dependenciesKind=""/>
      <Unknown name="F_max" dependencies="V" dependenciesKind="dependent"/>
      <Unknown name="t_O" dependencies="" dependenciesKind=""/>
      <Unknown name="a_max_g" dependencies="V" dependenciesKind="dependent"/>
      <Unknown name="steady" dependencies="" dependenciesKind=""/>
      <Unknown name="t_steady" dependencies="" dependenciesKind=""/>
      <Unknown name="x_steady" dependencies="" dependenciesKind=""/>
      <Unknown name="in_validity_range" dependencies="" dependenciesKind=""/>
      <Unknown name="stage" dependencies="" dependenciesKind=""/>
      <Unknown name="F_max_1" dependencies="V" dependenciesKind="dependent"/>
      <Unknown name="F_max_2" dependencies="V" dependenciesKind="dependent"/>
      <Unknown name="F_max_3" dependencies="V" dependenciesKind="dependent"/>
      <Unknown name="F_max_4" dependencies="V" dependenciesKind="dependent"/>
      <Unknown name="t_O_1" dependencies="" dependenciesKind=""/>
      <Unknown name="t_O_2" dependencies="" dependenciesKind=""/>
      <Unknown name="t_O_3" dependencies="" dependenciesKind=""/>
      <Unknown name="t_O_4" dependencies="" dependenciesKind=""/>
    </Outputs>
    <Derivatives>
      <Unknown name="der(V)" dependencies="V" dependenciesKind="dependent"/>
      <Unknown name="der(x)" dependencies="V" dependenciesKind="constant"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown name="D0"/>
      <Unknown name="CD0"/>
      <Unknown name="n"/>
      <Unknown name="beta"/>
      <Unknown name="CDA0"/>
      <Unknown name="t_f"/>
      <Unknown name="V_t"/>
      <Unknown name="R_m"/>
      <Unknown name="V"/>
      <Unknown name="x"/>
      <Unknown name="F_D"/>
      <Unknown name="a"/>
      <Unknown name="CDA"/>
      <Unknown name="F_max"/>
      <Unknown name="t_O"/>
      <Unknown name="a_max_g"/>
      <Unknown name="steady"/>
      <Unknown name="t_steady"/>
      <Unknown name="x_steady"/>
      <Unknown name="der(V)"/>
      <Unknown name="der(x)"/>
      <Unknown name="in_validity_range"/>
      <Unknown name="stage"/>
      <Unknown name="F_max_1"/>
      <Unknown name="F_max_2"/>
      <Unknown name="F_max_3"/>
      <Unknown name="F_max_4"/>
      <Unknown name="t_O_1"/>
      <Unknown name="t_O_2"/>
      <Unknown name="t_O_3"/>
      <Unknown name="t_O_4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
